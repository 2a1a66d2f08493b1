# The default house with guests: a glass of coke in the living room, the grandmother and a guest.
base: default
description: the default house with guests, a glass of coke on the coffee table
objects:
  - {id: coke_glass, kind: coke, state: glass, shape: cylinder, on: coffee_table, position: [2.4, 2.4], size: [0.035, 0.06], mass: 0.3, color: [0.45, 0.15, 0.05]}
people:
  grandmother: {room: living_room, position: [1.3, 1.6], yaw: 90}
  guest: {room: living_room, position: [3.0, 1.2], yaw: 90}
