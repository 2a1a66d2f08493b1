# A single-storey family bungalow, 14 m by 11 m, built round a square central hall.
# The hall opens onto six rooms. The living room and the kitchen also open into each
# other, and the master bedroom has an en-suite door into the bathroom, so the kitchen,
# the living room, the bathroom and the master bedroom can each be reached two ways.
# The study door and the bathroom's hall door are closed.
#
#  y
# 11 +-------------+----------+-------------+
#    | kitchen     | bathroom D master_     |
#    |  counter    |  (closed |  bedroom    |
#  7.5            D+---D-----+D            |
#  6 +-----D-------+  hall    |   bed       |
#    | living_room D          +-------------+ 5
#    |             +---D------D bedroom     |
#  3.5             |  study   |  (daughter) |
#    |   sofa      | (closed) |             |
#  0 +-------------+----------+-------------+  x
#    0             5          9             14
description: a single-storey family bungalow round a square hall, with a study, an en-suite bathroom and two ways into the kitchen
rooms:
  hall:           {rect: [5.0, 3.5, 9.0, 7.5], floor: [0.70, 0.62, 0.50]}
  living_room:    {rect: [0.0, 0.0, 5.0, 6.0], floor: [0.80, 0.72, 0.55]}
  kitchen:        {rect: [0.0, 6.0, 5.0, 11.0], floor: [0.62, 0.78, 0.86]}
  study:          {rect: [5.0, 0.0, 9.0, 3.5], floor: [0.66, 0.56, 0.44]}
  bathroom:       {rect: [5.0, 7.5, 9.0, 11.0], floor: [0.85, 0.90, 0.95]}
  bedroom:        {rect: [9.0, 0.0, 14.0, 5.0], floor: [0.86, 0.76, 0.84]}
  master_bedroom: {rect: [9.0, 5.0, 14.0, 11.0], floor: [0.78, 0.70, 0.86]}

doors:
  - {id: living_room, between: [hall, living_room], at: [5.0, 5.4], width: 1.0}
  - {id: kitchen, between: [hall, kitchen], at: [5.0, 6.9], width: 0.9}
  - {id: study, between: [hall, study], at: [8.2, 3.5], width: 0.9, open: false}
  - {id: bathroom, between: [hall, bathroom], at: [7.0, 7.5], width: 0.9, open: false}
  - {id: bedroom, between: [hall, bedroom], at: [9.0, 4.2], width: 0.9}
  - {id: master_bedroom, between: [hall, master_bedroom], at: [9.0, 6.7], width: 0.9}
  - {id: kitchen_living_room, between: [kitchen, living_room], at: [2.5, 6.0], width: 1.0}
  - {id: ensuite, between: [master_bedroom, bathroom], at: [9.0, 9.5], width: 0.9}

furniture:
  # hall
  - {id: shoe_cabinet, room: hall, rect: [5.0, 3.5, 6.0, 3.85], height: 1.0, color: [0.55, 0.40, 0.25]}
  # living room
  - {id: sofa, room: living_room, rect: [0.2, 0.2, 2.6, 1.1], height: 0.45, color: [0.35, 0.40, 0.55]}
  - {id: side_table, room: living_room, rect: [2.7, 0.2, 3.2, 0.7], height: 0.55}
  - {id: armchair, room: living_room, rect: [3.6, 0.3, 4.6, 1.2], height: 0.45, color: [0.55, 0.30, 0.25]}
  - {id: coffee_table, room: living_room, rect: [1.0, 1.8, 2.0, 2.5], height: 0.45}
  - {id: tv_stand, room: living_room, rect: [0.0, 2.8, 0.45, 4.4], height: 0.55}
  - {id: bookshelf, room: living_room, rect: [4.6, 1.8, 5.0, 3.4], height: 1.8, color: [0.45, 0.32, 0.20]}
  # kitchen
  - {id: kitchen_counter, room: kitchen, rect: [0.0, 10.4, 4.0, 11.0], height: 0.9}
  - {id: stove, room: kitchen, rect: [4.0, 10.4, 4.8, 11.0], height: 0.9, color: [0.2, 0.2, 0.2]}
  - {id: fridge, room: kitchen, rect: [0.0, 8.4, 0.7, 9.2], height: 1.8, color: [0.92, 0.92, 0.92]}
  - {id: kitchen_table, room: kitchen, rect: [1.6, 8.0, 3.1, 9.0], height: 0.75}
  # study
  - {id: desk, room: study, rect: [5.0, 0.0, 6.6, 0.7], height: 0.75, color: [0.50, 0.36, 0.22]}
  - {id: filing_cabinet, room: study, rect: [8.4, 0.0, 9.0, 0.6], height: 1.0, color: [0.5, 0.5, 0.55]}
  - {id: bookcase, room: study, rect: [5.0, 1.4, 5.4, 3.0], height: 2.0, color: [0.45, 0.32, 0.20]}
  # bathroom
  - {id: bathtub, room: bathroom, rect: [5.0, 9.3, 6.7, 11.0], height: 0.55}
  - {id: washbasin, room: bathroom, rect: [7.2, 10.5, 8.0, 11.0], height: 0.85}
  - {id: toilet, room: bathroom, rect: [5.0, 7.9, 5.5, 8.6], height: 0.4}
  # daughter's bedroom
  - {id: bed, room: bedroom, rect: [12.0, 2.8, 14.0, 5.0], height: 0.5, color: [0.85, 0.55, 0.65]}
  - {id: nightstand, room: bedroom, rect: [13.45, 2.2, 14.0, 2.75], height: 0.55}
  - {id: homework_desk, room: bedroom, rect: [10.5, 0.0, 12.0, 0.6], height: 0.75}
  - {id: wardrobe, room: bedroom, rect: [13.4, 0.0, 14.0, 1.6], height: 2.0}
  # master bedroom
  - {id: double_bed, room: master_bedroom, rect: [11.8, 7.0, 14.0, 9.0], height: 0.55, color: [0.80, 0.80, 0.70]}
  - {id: bedside_table, room: master_bedroom, rect: [13.45, 9.05, 14.0, 9.55], height: 0.55}
  - {id: dresser, room: master_bedroom, rect: [10.5, 10.45, 12.5, 11.0], height: 0.9}

places:
  - {id: wastebasket, kind: wastebasket, room: kitchen, position: [0.4, 7.4], size: [0.4, 0.4, 0.35]}
  - {id: study_wastebasket, kind: wastebasket, room: study, position: [7.0, 0.3], size: [0.3, 0.3, 0.3]}
  - {id: plant, kind: plant, room: living_room, position: [0.4, 5.0], size: [0.3, 0.3, 0.4]}
  - {id: bedroom_plant, kind: plant, room: master_bedroom, position: [13.6, 10.6], size: [0.3, 0.3, 0.35]}
  - {id: laundry_hamper, kind: hamper, room: bathroom, position: [8.6, 7.9], size: [0.4, 0.4, 0.5]}

objects:
  - {id: keys, kind: keys, state: box, shape: box, on: shoe_cabinet, position: [5.5, 3.7], size: [0.04, 0.03, 0.01], mass: 0.1}
  - {id: remote, kind: remote, state: box, shape: box, on: coffee_table, position: [1.3, 2.1], size: [0.02, 0.07, 0.0125]}
  - {id: magazine, kind: magazine, state: box, shape: box, on: side_table, size: [0.1, 0.14, 0.005], mass: 0.2}
  - {id: photo_album, kind: book, state: box, shape: box, on: bookshelf, position: [4.8, 2.6], size: [0.12, 0.15, 0.02], mass: 0.8}
  - {id: coke_can, kind: coke, state: can, shape: cylinder, on: kitchen_counter, position: [3.4, 10.7], size: [0.033, 0.06], mass: 0.35}
  - {id: water_bottle, kind: water, state: bottle, shape: cylinder, on: kitchen_counter, position: [1.0, 10.7], size: [0.035, 0.12], mass: 0.6}
  - {id: cup, kind: cup, state: cup, shape: cylinder, on: kitchen_table, position: [2.0, 8.5], size: [0.04, 0.05], hot: true}
  - {id: apple, kind: apple, shape: sphere, on: kitchen_table, position: [2.7, 8.3], size: [0.04], mass: 0.2}
  - {id: milk, kind: milk, state: bottle, shape: cylinder, on: fridge, size: [0.045, 0.12], mass: 1.0}
  - {id: laptop, kind: laptop, state: box, shape: box, on: desk, position: [5.8, 0.35], size: [0.17, 0.12, 0.01], mass: 1.5}
  - {id: pen, kind: pen, state: box, shape: box, on: desk, position: [6.4, 0.3], size: [0.07, 0.006, 0.006], mass: 0.02}
  - {id: dictionary, kind: book, state: box, shape: box, on: bookcase, position: [5.2, 2.2], size: [0.03, 0.1, 0.13], mass: 1.2}
  - {id: towel, kind: towel, state: box, shape: box, on: bathtub, position: [5.9, 9.6], size: [0.15, 0.1, 0.03], mass: 0.4}
  - {id: toothbrush_glass, kind: toothbrush, state: glass, shape: cylinder, on: washbasin, position: [7.4, 10.75], size: [0.035, 0.06], mass: 0.2}
  - {id: book, kind: book, state: box, shape: box, on: nightstand, position: [13.72, 2.47], size: [0.03, 0.08, 0.1]}
  - {id: teddy_bear, kind: teddy_bear, state: box, shape: box, on: bed, position: [13.3, 4.5], size: [0.1, 0.08, 0.12], mass: 0.3}
  - {id: pencil_case, kind: pencil_case, state: box, shape: box, on: homework_desk, position: [11.0, 0.3], size: [0.1, 0.04, 0.03], mass: 0.2}
  - {id: reading_glasses, kind: glasses, state: box, shape: box, on: bedside_table, size: [0.07, 0.03, 0.02], mass: 0.05}
  - {id: phone, kind: phone, state: box, shape: box, on: dresser, position: [11.0, 10.7], size: [0.04, 0.075, 0.005], mass: 0.2}
  - {id: jewellery_box, kind: jewellery_box, state: box, shape: box, on: dresser, position: [12.0, 10.7], size: [0.1, 0.07, 0.05], mass: 0.5}
  - {id: school_bag, kind: bag, state: box, shape: box, position: [10.4, 1.2, 0.15], size: [0.15, 0.1, 0.15], mass: 3.0}

people:
  grandmother: {room: living_room, position: [3.0, 2.2], yaw: 180}
  mother: {room: kitchen, position: [3.2, 9.7], yaw: 90}
  father: {room: study, position: [7.2, 1.6], yaw: -90}
  daughter: {room: bedroom, position: [11.2, 2.0], yaw: 0}

robot: {position: [7.0, 5.5], yaw: 90}

synonyms: {en suite: bathroom, office: study, our bedroom: master_bedroom, chest of drawers: dresser, hob: stove}
