# Two things in one command: each is brought in turn, the robot saying so first
# ("Two things: I will bring the coke first, then the cup.").
name: ambiguous_two_things
description: "Bring me a coke and a cup"
user: son
context: {location: bedroom, time: "13:00", noise: calm}
world: {base: default}
turns:
  - say: Bring me a coke and a cup
expect: {outcome: success}
