# "Close the door" in the living room, which has two open doors: the robot asks which.
name: ambiguous_door
description: "Close the door (said in the living room)"
user: grandmother
context: {location: living_room, time: "11:00", noise: calm}
world: {base: default, people: {grandmother: {room: living_room, position: [3.5, 1.6], yaw: 0}}}
turns:
  - say: Close the door
  - answer: the kitchen one
expect: {outcome: success, asks: 1}
