# Dev house E2 (written in this worktree, not held out): the dining room between the kitchen and
# the living room, each pair joined by a door, and a corridor along their north side with a door
# into the kitchen and one into the living room: every room of the row has two doors, so a route
# may take either. Off the corridor: a bedroom (a book on a nightstand against the north wall
# beside the bed, a jar on a 1.2 m dresser) and a bathroom whose door starts shut. Things on a
# counter, deep on the dining table, on a sideboard, a desk-like tv stand.
#
#  y
#  9 +----------------------+-----------+
#    | bed [ns]   dresser   | bathroom  |
#    |       bedroom        | (closed)  |
# 5.5+-----D----------------+----D------+-------------+
#    |            corridor                            |
#  4 +----D------+-----------+---------D-+------------+
#    | kitchen   D  dining   D   living  |
#    | counter   |  [table]  |   sofa tv |
#  0 +-----------+-----------+-----------+  x
#    0           4           8          12
description: a house with the dining room between the kitchen and the living room, and a corridor behind them
rooms:
  kitchen:  {rect: [0.0, 0.0, 4.0, 4.0], floor: [0.62, 0.78, 0.86]}
  dining_room: {rect: [4.0, 0.0, 8.0, 4.0], floor: [0.70, 0.55, 0.40]}
  living_room: {rect: [8.0, 0.0, 12.0, 4.0], floor: [0.80, 0.72, 0.55]}
  corridor: {rect: [0.0, 4.0, 12.0, 5.5], floor: [0.70, 0.70, 0.70]}
  bedroom:  {rect: [0.0, 5.5, 6.0, 9.0], floor: [0.78, 0.70, 0.86]}
  bathroom: {rect: [6.0, 5.5, 9.0, 9.0], floor: [0.85, 0.90, 0.95]}
doors:
  - {id: kitchen, between: [dining_room, kitchen], at: [4.0, 2.0], width: 1.0}
  - {id: dining_room, between: [living_room, dining_room], at: [8.0, 2.0], width: 1.0}
  - {id: kitchen_corridor, between: [corridor, kitchen], at: [2.0, 4.0], width: 0.9}
  - {id: living_room, between: [corridor, living_room], at: [10.0, 4.0], width: 0.9}
  - {id: bedroom, between: [corridor, bedroom], at: [3.0, 5.5], width: 0.9}
  - {id: bathroom, between: [corridor, bathroom], at: [7.5, 5.5], width: 0.8, open: false}
furniture:
  - {id: counter, room: kitchen, rect: [0.0, 0.0, 3.5, 0.6], height: 0.9}
  - {id: fridge, room: kitchen, rect: [0.0, 3.2, 0.7, 4.0], height: 1.9}
  - {id: dining_table, room: dining_room, rect: [5.0, 1.2, 7.0, 2.8], height: 0.75}
  - {id: sideboard, room: dining_room, rect: [5.2, 3.5, 6.8, 4.0], height: 0.9}
  - {id: sofa, room: living_room, rect: [10.5, 0.1, 11.9, 1.1], height: 0.45}
  - {id: tv_stand, room: living_room, rect: [11.5, 2.0, 12.0, 3.5], height: 0.5}
  - {id: bed, room: bedroom, rect: [0.3, 6.8, 2.3, 9.0], height: 0.5}
  - {id: nightstand, room: bedroom, rect: [2.35, 8.45, 2.85, 9.0], height: 0.55}
  - {id: dresser, room: bedroom, rect: [5.4, 7.0, 6.0, 8.4], height: 1.2}
  - {id: washbasin, room: bathroom, rect: [8.4, 8.4, 9.0, 9.0], height: 0.85}
places:
  - {id: wastebasket, kind: wastebasket, room: kitchen, position: [3.6, 3.6], size: [0.35, 0.35, 0.35]}
  - {id: plant, kind: plant, room: living_room, position: [11.7, 3.8], size: [0.3, 0.3, 0.35]}
objects:
  - {id: cup, kind: cup, state: cup, shape: cylinder, on: counter, position: [2.5, 0.3], size: [0.04, 0.05]}
  - {id: bread, kind: bread, state: box, shape: box, on: counter, position: [1.2, 0.3], size: [0.1, 0.05, 0.04], mass: 0.4}
  - {id: salt, kind: salt, state: cylinder, shape: cylinder, on: dining_table, position: [6.0, 2.0], size: [0.025, 0.05], mass: 0.2}
  - {id: napkins, kind: napkins, state: box, shape: box, on: sideboard, position: [6.0, 3.75], size: [0.06, 0.06, 0.02], mass: 0.1}
  - {id: remote, kind: remote, state: box, shape: box, on: tv_stand, position: [11.75, 2.6], size: [0.02, 0.07, 0.0125]}
  - {id: book, kind: book, state: box, shape: box, on: nightstand, position: [2.6, 8.72], size: [0.03, 0.08, 0.1]}
  - {id: jam, kind: jam, state: jar, shape: cylinder, on: dresser, position: [5.7, 7.7], size: [0.04, 0.05], mass: 0.4}
  - {id: toothbrush, kind: toothbrush, state: box, shape: box, on: washbasin, position: [8.7, 8.7], size: [0.01, 0.09, 0.01], mass: 0.05}
people:
  mother: {room: kitchen, position: [2.0, 2.0], yaw: 0}
  grandmother: {room: living_room, position: [9.5, 1.5], yaw: 180}
  daughter: {room: bedroom, position: [4.0, 7.0], yaw: 90}
robot: {position: [6.0, 4.75], yaw: 0}
