# The user model learns: after "a can is also O.K." once, the second request does not ask.
name: learned_preference
description: "Bring me a coke twice: the can preference is learned after the first answer"
user: son
context: {location: bedroom, time: "01:00", noise: calm}
world:
  base: default
  people: {son: {room: bedroom, position: [2.9, 6.5], yaw: -90}}
  objects:  # a second can: the first one is handed over
    - {id: coke_can_2, kind: coke, state: can, shape: cylinder, on: kitchen_counter,
       position: [8.6, 1.7], size: [0.033, 0.06], mass: 0.35, color: [0.85, 0.05, 0.05]}
turns:
  - say: Bring me a coke
  - answer: A can of coke is also O.K.
  - say: Bring me a coke
expect: {outcome: success, asks: 1}
