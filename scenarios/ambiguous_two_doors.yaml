# Two doors in one command: closed one after the other, in the order said. The robot can only
# push a door shut from the side it swings to, so it goes back through the kitchen door to
# reach the bedroom door, and says that the kitchen door is open again.
name: ambiguous_two_doors
description: "Close the kitchen door and the bedroom door: two commands in turn, and what is undone said"
user: father
context: {location: bedroom, time: "10:00", noise: calm}
world: default
turns:
  - say: Close the kitchen door and the bedroom door
expect: {outcome: success}
