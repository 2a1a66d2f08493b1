# A single-storey family house: kitchen -> dining room -> living room along the south side, and from the
# living room a hall leading north to the parents' bedroom, the bathroom and the kids' room.
#
#  y
# 11                              +-----------+
#                                 | kids_room |
# 10       +----------+-----+     |  desk bed |
#          | bedroom  |     D(open)           |
#  8       |  bed     D hall+-----+-----------+
#          | (closed) |     D(closed) bathroom|
# 5.5      |          +--D--+-----------------+
# 4.5 +----+----------+  (open)               |
#     | kitchen | dining    D  living_room    |
#     |counter  D  table    D(open) sofa  tv  |
#  0  +---------+----------+------------------+
#     0         4          8    10            13   x
description: a family house with a dining room between the kitchen and the living room, and a hall to two bedrooms and a bathroom

rooms:
  kitchen:     {rect: [0.0, 0.0, 4.0, 4.5], floor: [0.85, 0.85, 0.80]}
  dining_room: {rect: [4.0, 0.0, 8.0, 4.5], floor: [0.72, 0.55, 0.38]}
  living_room: {rect: [8.0, 0.0, 13.0, 5.5], floor: [0.80, 0.72, 0.55]}
  hall:        {rect: [8.0, 5.5, 10.0, 10.0], floor: [0.70, 0.70, 0.70]}
  bedroom:     {rect: [4.0, 4.5, 8.0, 10.0], floor: [0.78, 0.70, 0.86]}
  bathroom:    {rect: [10.0, 5.5, 13.0, 8.0], floor: [0.85, 0.90, 0.95]}
  kids_room:   {rect: [10.0, 8.0, 13.0, 11.0], floor: [0.70, 0.85, 0.70]}

doors:
  - {id: kitchen, between: [kitchen, dining_room], at: [4.0, 3.5], width: 1.0, open: true}
  - {id: dining_room, between: [dining_room, living_room], at: [8.0, 2.0], width: 1.2, open: true}
  - {id: hall, between: [living_room, hall], at: [9.0, 5.5], width: 1.0, open: true}
  - {id: bedroom, between: [hall, bedroom], at: [8.0, 7.5], width: 0.9, open: false}
  - {id: bathroom, between: [hall, bathroom], at: [10.0, 6.5], width: 0.9, open: false}
  - {id: kids_room, between: [hall, kids_room], at: [10.0, 9.2], width: 0.9, open: true}

furniture:
  # kitchen
  - {id: kitchen_counter, room: kitchen, rect: [0.0, 0.3, 0.6, 3.8], height: 0.9, color: [0.9, 0.9, 0.88]}
  - {id: fridge, room: kitchen, rect: [0.0, 3.8, 0.7, 4.5], height: 1.8, color: [0.95, 0.95, 0.95]}
  # dining room
  - {id: dining_table, room: dining_room, rect: [5.1, 1.0, 6.5, 2.4], height: 0.75, color: [0.45, 0.3, 0.18]}
  - {id: sideboard, room: dining_room, rect: [5.5, 4.0, 7.3, 4.5], height: 0.85, color: [0.4, 0.26, 0.15]}
  # living room
  - {id: sofa, room: living_room, rect: [10.0, 0.1, 12.2, 1.0], height: 0.45, color: [0.3, 0.35, 0.55]}
  - {id: coffee_table, room: living_room, rect: [10.4, 1.7, 11.8, 2.4], height: 0.45, color: [0.55, 0.4, 0.25]}
  - {id: armchair, room: living_room, rect: [12.2, 1.6, 13.0, 2.4], height: 0.45, color: [0.55, 0.3, 0.3]}
  - {id: tv_stand, room: living_room, rect: [10.8, 5.1, 12.6, 5.5], height: 0.55, color: [0.2, 0.2, 0.2]}
  # parents' bedroom
  - {id: bed, room: bedroom, rect: [4.0, 6.6, 6.1, 8.4], height: 0.55, color: [0.9, 0.85, 0.75]}
  - {id: nightstand, room: bedroom, rect: [4.0, 8.5, 4.5, 9.0], height: 0.55, color: [0.5, 0.35, 0.2]}
  - {id: wardrobe, room: bedroom, rect: [6.2, 9.4, 7.8, 10.0], height: 2.0, color: [0.5, 0.35, 0.2]}
  # bathroom
  - {id: bathtub, room: bathroom, rect: [11.2, 7.3, 13.0, 8.0], height: 0.55, color: [0.97, 0.97, 0.97]}
  - {id: washbasin, room: bathroom, rect: [12.4, 5.5, 13.0, 6.3], height: 0.85, color: [0.97, 0.97, 0.97]}
  - {id: toilet, room: bathroom, rect: [11.4, 5.5, 11.9, 6.1], height: 0.4, color: [0.97, 0.97, 0.97]}
  # kids' room
  - {id: kids_bed, room: kids_room, rect: [11.0, 9.9, 13.0, 11.0], height: 0.5, color: [0.6, 0.75, 0.9]}
  - {id: desk, room: kids_room, rect: [12.2, 8.0, 13.0, 9.3], height: 0.75, color: [0.75, 0.6, 0.4]}

places:
  - {id: wastebasket, kind: wastebasket, room: kitchen, position: [3.2, 0.35], size: [0.4, 0.4, 0.35]}
  - {id: plant, kind: plant, room: living_room, position: [12.6, 4.4], size: [0.35, 0.35, 0.6]}

objects:
  - {id: cup, kind: cup, state: cup, shape: cylinder, on: kitchen_counter, position: [0.3, 2.0], size: [0.04, 0.05]}
  - {id: coke_can, kind: coke, state: can, shape: cylinder, on: dining_table, position: [5.5, 1.5], size: [0.033, 0.06], mass: 0.35}
  - {id: water_bottle, kind: water, state: bottle, shape: cylinder, on: dining_table, position: [6.0, 2.0], size: [0.035, 0.11], mass: 0.55}
  - {id: apple, kind: apple, state: sphere, shape: sphere, on: dining_table, position: [6.1, 1.4], size: [0.04], mass: 0.2}
  - {id: keys, kind: keys, state: box, shape: box, on: sideboard, position: [6.8, 4.25], size: [0.04, 0.03, 0.01], mass: 0.1}
  - {id: remote, kind: remote, state: box, shape: box, on: coffee_table, position: [11.0, 2.0], size: [0.02, 0.07, 0.0125]}
  - {id: book, kind: book, state: box, shape: box, on: nightstand, position: [4.25, 8.75], size: [0.03, 0.08, 0.1]}
  - {id: mug, kind: mug, state: cup, shape: cylinder, on: desk, position: [12.6, 8.4], size: [0.045, 0.05]}
  - {id: watering_can, kind: watering_can, state: can, shape: box, position: [2.0, 0.4], size: [0.06, 0.1, 0.11], mass: 1.5, water: 0.8, color: [0.2, 0.6, 0.3]}

people:
  father: {room: living_room, position: [11.2, 3.4], yaw: 90}
  mother: {room: kitchen, position: [2.0, 2.0], yaw: 180}
  daughter: {room: dining_room, position: [4.6, 1.5], yaw: 0}
  son: {room: kids_room, position: [11.5, 8.8], yaw: 0}
  grandmother: {room: bedroom, position: [6.8, 5.5], yaw: 90}

robot: {position: [9.8, 3.5], yaw: 180}

synonyms: {buffet: sideboard, telly stand: tv_stand, granny: grandmother, kids' room: kids_room}
