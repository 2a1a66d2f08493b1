# A two-bedroom family flat: an east-west hallway with the parents' bedroom at its west end, the living room and kitchen (joined by their own door) to the south, and the kids' room and bathroom to the north.
#
#  y
#  8 +-----------+-----------+-------------+
#    | bedroom   | kids_room |  bathroom   |
#    |  bed [ns] | bunk desk |  basin  tub |
#  5 |  dresser  +----D------+---D(closed)-+
#    |           D  hallway          [shoe]|   robot near the front (east) end
# 3.6+-----------+----D------+---D---------+
#    |  living_room    [tv]  |  kitchen    |
#    |  [ct]               D |   [table]   |
#    |  sofa     bookshelf   | counter frid|
#  0 +-----------------------+-------------+ x
#    0           3           5   6.2       9
description: a two-bedroom family flat off an east-west hallway, with a kids' room and a kitchen that also opens to the living room

rooms:
  hallway:     {rect: [3.0, 3.6, 9.0, 5.0], floor: [0.70, 0.66, 0.60]}
  living_room: {rect: [0.0, 0.0, 5.0, 3.6], floor: [0.80, 0.72, 0.55]}
  kitchen:     {rect: [5.0, 0.0, 9.0, 3.6], floor: [0.62, 0.78, 0.86]}
  bedroom:     {rect: [0.0, 3.6, 3.0, 8.0], floor: [0.78, 0.70, 0.86]}
  kids_room:   {rect: [3.0, 5.0, 6.2, 8.0], floor: [0.90, 0.82, 0.55]}
  bathroom:    {rect: [6.2, 5.0, 9.0, 8.0], floor: [0.85, 0.90, 0.95]}

doors:
  - {id: bedroom, between: [hallway, bedroom], at: [3.0, 4.3], width: 0.9, open: false}
  - {id: living_room, between: [hallway, living_room], at: [4.5, 3.6], width: 0.9, open: true}
  - {id: kitchen, between: [hallway, kitchen], at: [7.0, 3.6], width: 0.9, open: true}
  - {id: living_room_kitchen, between: [living_room, kitchen], at: [5.0, 1.8], width: 1.0, open: true}
  - {id: kids_room, between: [hallway, kids_room], at: [5.0, 5.0], width: 0.9, open: true}
  - {id: bathroom, between: [hallway, bathroom], at: [6.9, 5.0], width: 0.9, open: false}

furniture:
  # hallway
  - {id: shoe_cabinet, room: hallway, rect: [8.6, 3.65, 8.95, 4.3], height: 1.0, color: [0.45, 0.30, 0.20]}
  # living room
  - {id: sofa, room: living_room, rect: [0.2, 0.2, 2.6, 1.1], height: 0.45, color: [0.30, 0.35, 0.55]}
  - {id: coffee_table, room: living_room, rect: [0.9, 1.5, 1.9, 2.1], height: 0.42, color: [0.55, 0.40, 0.25]}
  - {id: tv_stand, room: living_room, rect: [0.8, 3.1, 2.8, 3.55], height: 0.5, color: [0.2, 0.2, 0.2]}
  - {id: bookshelf, room: living_room, rect: [3.0, 0.1, 3.9, 0.45], height: 1.0, color: [0.60, 0.45, 0.30]}
  # kitchen
  - {id: counter, room: kitchen, rect: [6.2, 0.0, 9.0, 0.6], height: 0.9, color: [0.9, 0.9, 0.88]}
  - {id: fridge, room: kitchen, rect: [8.4, 0.6, 9.0, 1.3], height: 1.8, color: [0.95, 0.95, 0.95]}
  - {id: kitchen_table, room: kitchen, rect: [6.6, 1.4, 7.8, 2.2], height: 0.75, color: [0.65, 0.50, 0.35]}
  # parents' bedroom
  - {id: wardrobe, room: bedroom, rect: [0.05, 3.65, 1.85, 4.25], height: 2.0, color: [0.50, 0.38, 0.28]}
  - {id: bed, room: bedroom, rect: [0.2, 5.9, 1.8, 7.9], height: 0.5, color: [0.85, 0.85, 0.95]}
  - {id: nightstand, room: bedroom, rect: [1.85, 7.35, 2.35, 7.85], height: 0.55, color: [0.5, 0.35, 0.2]}
  - {id: dresser, room: bedroom, rect: [2.4, 6.2, 2.95, 7.2], height: 0.9, color: [0.55, 0.40, 0.25]}
  # kids' room
  - {id: bunk_bed, room: kids_room, rect: [3.1, 5.95, 4.1, 7.95], height: 1.7, color: [0.35, 0.55, 0.75]}
  - {id: desk, room: kids_room, rect: [4.8, 7.4, 6.1, 7.95], height: 0.72, color: [0.85, 0.75, 0.55]}
  - {id: toy_box, room: kids_room, rect: [5.5, 6.0, 6.15, 6.5], height: 0.45, color: [0.85, 0.30, 0.30]}
  # bathroom
  - {id: washbasin, room: bathroom, rect: [6.25, 6.6, 6.8, 7.2], height: 0.85, color: [0.95, 0.95, 0.95]}
  - {id: bathtub, room: bathroom, rect: [7.25, 7.2, 8.95, 7.95], height: 0.55, color: [0.95, 0.95, 0.95]}
  - {id: toilet, room: bathroom, rect: [8.4, 5.2, 8.95, 5.9], height: 0.45, color: [0.95, 0.95, 0.95]}

places:
  - {id: wastebasket, kind: wastebasket, room: kitchen, position: [5.9, 0.35], size: [0.4, 0.4, 0.35]}
  - {id: plant, kind: plant, room: living_room, position: [0.35, 3.15], size: [0.35, 0.35, 0.6]}

objects:
  - {id: keys, kind: keys, state: bunch, shape: box, on: shoe_cabinet, position: [8.78, 3.95], size: [0.04, 0.03, 0.01], mass: 0.1}
  - {id: remote, kind: remote, state: box, shape: box, on: coffee_table, position: [1.5, 1.8], size: [0.02, 0.07, 0.0125]}
  - {id: water_bottle, kind: water, state: bottle, shape: cylinder, on: coffee_table, position: [1.15, 1.85], size: [0.035, 0.11], mass: 0.55}
  - {id: coke_can, kind: coke, state: can, shape: cylinder, on: counter, position: [7.0, 0.3], size: [0.033, 0.06], mass: 0.35}
  - {id: cup, kind: cup, state: cup, shape: cylinder, on: kitchen_table, position: [7.0, 1.8], size: [0.04, 0.05]}
  - {id: watering_can, kind: watering_can, state: can, shape: cylinder, position: [8.7, 1.55], room: kitchen, size: [0.07, 0.14], mass: 1.0, water: 0.6, color: [0.2, 0.6, 0.3]}
  - {id: book, kind: book, state: box, shape: box, on: nightstand, position: [2.1, 7.6], size: [0.03, 0.08, 0.1]}
  - {id: mug, kind: mug, state: cup, shape: cylinder, on: desk, position: [5.6, 7.65], size: [0.045, 0.05], hot: true}
  - {id: teddy_bear, kind: teddy_bear, state: toy, shape: box, on: toy_box, position: [5.8, 6.25], size: [0.08, 0.06, 0.1], mass: 0.2}
  - {id: hairbrush, kind: hairbrush, state: box, shape: box, on: washbasin, position: [6.5, 6.9], size: [0.02, 0.1, 0.015], mass: 0.1}

people:
  father: {room: bedroom, position: [1.2, 5.0], yaw: 90}
  mother: {room: kitchen, position: [8.3, 2.6], yaw: 180}
  grandmother: {room: living_room, position: [0.5, 2.6], yaw: 0}
  guest: {room: living_room, position: [2.6, 2.5], yaw: 180}
  son: {room: kids_room, position: [4.5, 6.5], yaw: 0}
  daughter: {room: kids_room, position: [5.4, 7.0], yaw: 90}

robot: {position: [8.2, 4.5], yaw: 180}

synonyms: {"child's room": kids_room, "kids' room": kids_room, master bedroom: bedroom, loo: bathroom, bunk: bunk_bed, shoe rack: shoe_cabinet, teddy: teddy_bear}
