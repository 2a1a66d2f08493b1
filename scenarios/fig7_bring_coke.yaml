# The paper's Fig. 7 reference run: the shipped case is for a *glass* of coke, the default
# world has a *can* in the kitchen, so the robot asks; the son is 20, so no polite manner.
name: fig7_bring_coke
description: "Bring me a coke: glass case, can in the world, the user accepts a can (Fig. 7)"
user: son
context: {location: bedroom, time: "01:00", noise: calm}
world: {base: default, people: {son: {room: bedroom, position: [2.9, 6.5], yaw: -90}}}
turns:
  - say: Bring me a coke
  - answer: A can of coke is also O.K.
expect: {outcome: success, asks: 1, retained: true}   # a new case: a can of coke for the son (step 20)
