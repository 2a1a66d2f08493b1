# A studio flat: one main room (kitchen corner on the east wall, sofa corner in the south-west,
# bed in the north-west) with a small bathroom off its north wall behind a closed door.
description: a studio flat with a kitchen corner, a sleeping area, a sofa corner and a small bathroom
#
#  y
# 7.2              +-----------+
#                  | shower  wc|
#                  |     basin |
#  5 +-------------+--D(closed)+
#    | bed  [ns] wardrobe      |
#    |                  fridge |
#  3 |                         |
#    |sofa [ct] tv    [table] counter
#    |                 wb      |
#  0 +-------------------------+  x
#    0                   4.5  6.5
rooms:
  main_room: {rect: [0.0, 0.0, 6.5, 5.0], floor: [0.80, 0.72, 0.55]}
  bathroom:  {rect: [4.5, 5.0, 6.5, 7.2], floor: [0.85, 0.90, 0.95]}

doors:   # on the wall y = 5.0 that the main room shares with the bathroom (x 4.5 to 6.5)
  - {id: bathroom, between: [main_room, bathroom], at: [5.1, 5.0], width: 0.8, open: false}

furniture:
  # kitchen corner, along the east wall
  - {id: kitchen_counter, room: main_room, rect: [5.9, 0.0, 6.5, 2.6], height: 0.9, color: [0.9, 0.9, 0.88]}
  - {id: fridge, room: main_room, rect: [5.9, 2.6, 6.5, 3.2], height: 1.8, color: [0.95, 0.95, 0.95]}
  - {id: kitchen_table, room: main_room, rect: [4.3, 1.0, 5.1, 1.8], height: 0.75, color: [0.6, 0.45, 0.3]}
  # sofa corner, south-west
  - {id: sofa, room: main_room, rect: [0.0, 0.3, 0.9, 2.3], height: 0.45, color: [0.3, 0.4, 0.6]}
  - {id: coffee_table, room: main_room, rect: [1.3, 0.9, 1.9, 1.7], height: 0.45, color: [0.55, 0.4, 0.25]}
  - {id: tv_stand, room: main_room, rect: [2.9, 0.7, 3.3, 1.9], height: 0.6, color: [0.2, 0.2, 0.2]}
  # sleeping area, north-west
  - {id: bed, room: main_room, rect: [0.0, 3.0, 1.6, 5.0], height: 0.5, color: [0.85, 0.85, 0.95]}
  - {id: nightstand, room: main_room, rect: [1.65, 4.5, 2.1, 4.95], height: 0.55, color: [0.5, 0.35, 0.2]}
  - {id: wardrobe, room: main_room, rect: [2.4, 4.4, 3.6, 5.0], height: 2.0, color: [0.7, 0.6, 0.45]}
  # bathroom
  - {id: shower, room: bathroom, rect: [4.5, 6.2, 5.4, 7.2], height: 0.15, color: [0.9, 0.95, 1.0]}
  - {id: toilet, room: bathroom, rect: [5.9, 6.5, 6.5, 7.2], height: 0.45, color: [1.0, 1.0, 1.0]}
  - {id: washbasin, room: bathroom, rect: [6.0, 5.9, 6.5, 6.45], height: 0.85, color: [1.0, 1.0, 1.0]}

places:
  - {id: wastebasket, kind: wastebasket, room: main_room, position: [5.6, 0.3], size: [0.3, 0.3, 0.35]}
  - {id: plant, kind: plant, room: main_room, position: [2.4, 0.3], size: [0.3, 0.3, 0.5]}

objects:
  - {id: remote, kind: remote, state: box, shape: box, on: sofa, position: [0.45, 1.6], size: [0.02, 0.07, 0.0125]}
  - {id: book, kind: book, state: box, shape: box, on: coffee_table, position: [1.6, 1.3], size: [0.08, 0.11, 0.015]}
  - {id: water_bottle, kind: water, state: bottle, shape: cylinder, on: nightstand, position: [1.8, 4.65], size: [0.035, 0.12], mass: 0.55}
  - {id: cup, kind: cup, state: cup, shape: cylinder, on: kitchen_table, position: [4.55, 1.4], size: [0.04, 0.05]}
  - {id: coke_can, kind: coke, state: can, shape: cylinder, on: kitchen_counter, position: [6.2, 1.8], size: [0.033, 0.06], mass: 0.35}
  - {id: keys, kind: keys, state: bunch, shape: box, on: tv_stand, position: [3.1, 1.6], size: [0.03, 0.04, 0.01], mass: 0.1}
  - {id: hairbrush, kind: hairbrush, state: box, shape: box, on: washbasin, position: [6.3, 6.2], size: [0.03, 0.1, 0.02], mass: 0.1}
  - {id: watering_can, kind: watering_can, state: can, shape: cylinder, room: main_room, position: [2.75, 0.3], size: [0.06, 0.1], mass: 0.8, water: 0.6}

people:
  mother: {room: main_room, position: [5.4, 2.2], yaw: 0}
  daughter: {room: main_room, position: [2.0, 3.5], yaw: 180}
  guest: {room: main_room, position: [2.3, 2.5], yaw: -90}

robot: {position: [3.6, 3.0], yaw: 180}

synonyms: {studio: main_room, loo: bathroom, bedside table: nightstand}
