# Dev house E1 (written in this worktree, not held out): a flat with a 1.3 m hallway and five
# doors off it. The study door opens into the hallway, across it (its panel stands square to
# the wall, 0.77 m into a 1.3 m hallway: the robot swings it into the study to pass); the living
# room has two doors (the hallway, the bedroom); the bathroom door starts shut. A trophy on a
# 1.9 m bookshelf (out of the arm's reach: refused), a vase on a 1.5 m shelf, a book on a
# nightstand in the corner between the bed and the north wall, keys on a dresser, a model car
# on a tall shelf in the study.
#
#  y
#  8 +-----------+----+-----------+
#    | bed  [ns] |    |   study   |
#    | bedroom   D  h D (into h)  |
#  5.5           |  a +-----------+
#    | dresser   |  l | bathroom  |
#  4 +----D------+  l D (closed)  |
#    | bookshelf |  w +-----------+ 3.5
#    | living    D  a |  kitchen  |
#    |shelf  sofa|  y D  counter  |
#  0 +-----------+----+-----------+  x
#    0           3   4.3          8
description: a flat with a hallway and five doors, a trophy on a high bookshelf and a book on a corner nightstand
rooms:
  hallway:     {rect: [3.0, 0.0, 4.3, 8.0], floor: [0.70, 0.70, 0.70]}
  living_room: {rect: [0.0, 0.0, 3.0, 4.0], floor: [0.80, 0.72, 0.55]}
  bedroom:     {rect: [0.0, 4.0, 3.0, 8.0], floor: [0.78, 0.70, 0.86]}
  kitchen:     {rect: [4.3, 0.0, 8.0, 3.5], floor: [0.62, 0.78, 0.86]}
  bathroom:    {rect: [4.3, 3.5, 8.0, 5.5], floor: [0.85, 0.90, 0.95]}
  study:       {rect: [4.3, 5.5, 8.0, 8.0], floor: [0.75, 0.80, 0.70]}
doors:
  - {id: living_room, between: [hallway, living_room], at: [3.0, 2.0], width: 0.9}
  - {id: bedroom, between: [hallway, bedroom], at: [3.0, 6.5], width: 0.8}
  - {id: kitchen, between: [hallway, kitchen], at: [4.3, 1.5], width: 0.9}
  - {id: bathroom, between: [hallway, bathroom], at: [4.3, 4.5], width: 0.8, open: false}
  - {id: study, between: [study, hallway], at: [4.3, 6.0], width: 0.8}
  - {id: living_bedroom, between: [living_room, bedroom], at: [2.2, 4.0], width: 0.8}
furniture:
  - {id: sofa, room: living_room, rect: [0.1, 0.1, 2.0, 0.9], height: 0.45}
  - {id: coffee_table, room: living_room, rect: [1.2, 1.6, 2.0, 2.3], height: 0.45}
  - {id: bookshelf, room: living_room, rect: [0.0, 3.6, 0.9, 4.0], height: 1.9}
  - {id: shelf, room: living_room, rect: [0.0, 1.3, 0.4, 2.0], height: 1.5}
  - {id: bed, room: bedroom, rect: [0.0, 5.6, 1.6, 7.6], height: 0.5}
  - {id: nightstand, room: bedroom, rect: [1.65, 7.5, 2.15, 8.0], height: 0.55}
  - {id: dresser, room: bedroom, rect: [0.0, 4.1, 0.5, 5.0], height: 0.9}
  - {id: counter, room: kitchen, rect: [7.4, 0.0, 8.0, 3.5], height: 0.9}
  - {id: kitchen_table, room: kitchen, rect: [5.5, 1.8, 6.5, 2.6], height: 0.75}
  - {id: washbasin, room: bathroom, rect: [7.4, 3.5, 8.0, 4.2], height: 0.85}
  - {id: desk, room: study, rect: [6.8, 7.4, 8.0, 8.0], height: 0.75}
  - {id: tall_shelf, room: study, rect: [7.6, 5.6, 8.0, 6.8], height: 1.5}
places:
  - {id: wastebasket, kind: wastebasket, room: kitchen, position: [5.0, 3.1], size: [0.35, 0.35, 0.35]}
  - {id: plant, kind: plant, room: living_room, position: [0.3, 2.9], size: [0.3, 0.3, 0.35]}
objects:
  - {id: remote, kind: remote, state: box, shape: box, on: coffee_table, position: [1.6, 1.95], size: [0.02, 0.07, 0.0125]}
  - {id: trophy, kind: trophy, shape: cylinder, on: bookshelf, position: [0.45, 3.8], size: [0.04, 0.08], mass: 0.4}
  - {id: vase, kind: vase, shape: cylinder, on: shelf, position: [0.2, 1.65], size: [0.05, 0.1], mass: 0.5}
  - {id: book, kind: book, state: box, shape: box, on: nightstand, position: [1.9, 7.75], size: [0.03, 0.08, 0.1]}
  - {id: keys, kind: keys, state: box, shape: box, on: dresser, position: [0.25, 4.5], size: [0.03, 0.04, 0.01], mass: 0.1}
  - {id: cup, kind: cup, state: cup, shape: cylinder, on: counter, position: [7.7, 1.5], size: [0.04, 0.05]}
  - {id: soap, kind: soap, state: box, shape: box, on: washbasin, position: [7.7, 3.85], size: [0.04, 0.025, 0.015], mass: 0.1}
  - {id: phone, kind: phone, state: box, shape: box, on: desk, position: [7.4, 7.75], size: [0.04, 0.075, 0.005], mass: 0.2}
  - {id: model_car, kind: model_car, state: box, shape: box, on: tall_shelf, position: [7.8, 6.2], size: [0.04, 0.08, 0.03], mass: 0.2}
people:
  mother: {room: kitchen, position: [6.0, 1.0], yaw: 90}
  father: {room: study, position: [6.0, 7.0], yaw: 0}
  son: {room: living_room, position: [2.0, 3.0], yaw: 180}
robot: {position: [3.65, 1.0], yaw: 90}
