# A city flat: one big open-plan kitchen and living room, a small entrance hall, a bedroom, a study-bedroom and a bathroom.
description: city flat with an open-plan kitchen-living room, entrance hall, bedroom, study and bathroom
rooms:
  living_room: {rect: [0.0, 0.0, 6.0, 5.0], floor: [0.80, 0.72, 0.55]}
  hall:        {rect: [6.0, 0.0, 8.0, 5.0], floor: [0.70, 0.70, 0.70]}
  bedroom:     {rect: [4.0, 5.0, 8.0, 8.5], floor: [0.78, 0.70, 0.86]}
  study:       {rect: [8.0, 2.5, 11.0, 6.0], floor: [0.75, 0.80, 0.70]}
  bathroom:    {rect: [8.0, 0.0, 11.0, 2.5], floor: [0.85, 0.90, 0.95]}

doors:
  - {id: living_room, between: [hall, living_room], at: [6.0, 1.5], width: 1.0, open: true}
  - {id: bathroom, between: [hall, bathroom], at: [8.0, 1.2], width: 0.9, open: false}
  - {id: study, between: [hall, study], at: [8.0, 3.8], width: 0.9, open: true}
  - {id: bedroom, between: [hall, bedroom], at: [7.0, 5.0], width: 0.9, open: false}

furniture:
  # kitchen units along the west wall of the big room
  - {id: kitchen_counter, room: living_room, rect: [0.0, 0.2, 0.6, 3.4], height: 0.9, color: [0.9, 0.9, 0.88]}
  - {id: fridge, room: living_room, rect: [0.0, 3.4, 0.7, 4.1], height: 1.8, color: [0.95, 0.95, 0.95]}
  - {id: dining_table, room: living_room, rect: [1.5, 1.2, 2.7, 2.1], height: 0.75, color: [0.55, 0.38, 0.22]}
  # living area
  - {id: sofa, room: living_room, rect: [3.0, 0.3, 4.8, 1.1], height: 0.45, color: [0.3, 0.35, 0.5]}
  - {id: coffee_table, room: living_room, rect: [3.4, 1.7, 4.4, 2.3], height: 0.45}
  - {id: tv_stand, room: living_room, rect: [3.0, 4.5, 4.8, 4.9], height: 0.5}
  - {id: tv, room: living_room, rect: [3.35, 4.9, 4.45, 5.0], height: 1.2, color: [0.1, 0.1, 0.12]}   # flat TV on the wall behind the stand
  - {id: armchair, room: living_room, rect: [5.0, 3.5, 5.7, 4.2], height: 0.45, color: [0.5, 0.3, 0.3]}
  # hall
  - {id: shoe_rack, room: hall, rect: [6.0, 3.2, 6.35, 4.0], height: 0.5}
  # bedroom
  - {id: bed, room: bedroom, rect: [5.0, 6.3, 6.8, 8.5], height: 0.5}
  - {id: nightstand, room: bedroom, rect: [4.45, 7.9, 4.95, 8.4], height: 0.55}
  - {id: wardrobe, room: bedroom, rect: [4.0, 5.8, 4.6, 7.3], height: 2.0}
  # study (the second bedroom)
  - {id: desk, room: study, rect: [10.3, 3.8, 11.0, 5.2], height: 0.75}
  - {id: sofa_bed, room: study, rect: [9.2, 2.5, 11.0, 3.3], height: 0.45}
  - {id: bookshelf, room: study, rect: [9.0, 5.6, 10.6, 6.0], height: 1.8}
  # bathroom
  - {id: bathtub, room: bathroom, rect: [9.3, 0.0, 11.0, 0.8], height: 0.55}
  - {id: toilet, room: bathroom, rect: [10.4, 1.2, 11.0, 1.7], height: 0.4}
  - {id: washbasin, room: bathroom, rect: [9.2, 2.0, 10.0, 2.5], height: 0.85}

places:
  - {id: wastebasket, kind: wastebasket, room: living_room, position: [0.9, 0.3], size: [0.4, 0.4, 0.35]}
  - {id: plant, kind: plant, room: living_room, position: [0.35, 4.6], size: [0.35, 0.35, 0.5]}

objects:
  - {id: cup, kind: cup, state: cup, shape: cylinder, on: dining_table, position: [2.1, 1.65], size: [0.04, 0.05]}
  - {id: coke_can, kind: coke, state: can, shape: cylinder, on: kitchen_counter, position: [0.3, 2.5], size: [0.033, 0.06], mass: 0.35}
  - {id: water_bottle, kind: water, state: bottle, shape: cylinder, on: nightstand, size: [0.035, 0.12], mass: 0.6}
  - {id: book, kind: book, state: box, shape: box, on: desk, position: [10.6, 4.8], size: [0.08, 0.11, 0.015]}
  - {id: laptop, kind: laptop, state: box, shape: box, on: desk, position: [10.65, 4.2], size: [0.12, 0.17, 0.01], mass: 1.5}
  - {id: remote, kind: remote, state: box, shape: box, on: coffee_table, position: [3.9, 2.0], size: [0.02, 0.07, 0.0125]}
  - {id: watering_can, kind: watering_can, state: can, shape: cylinder, room: living_room, position: [1.0, 4.6], size: [0.07, 0.12], mass: 1.2, water: 0.6}
  - {id: towel, kind: towel, state: box, shape: box, on: washbasin, size: [0.12, 0.1, 0.02], mass: 0.4}
  - {id: keys, kind: keys, state: box, shape: box, on: shoe_rack, size: [0.04, 0.03, 0.01], mass: 0.1}

people:
  father: {room: study, position: [9.5, 4.5], yaw: 0}
  mother: {room: living_room, position: [1.1, 2.8], yaw: 180}
  son: {room: living_room, position: [3.9, 3.2], yaw: 90}
  grandmother: {room: bedroom, position: [5.5, 5.8], yaw: 90}

robot: {position: [6.9, 3.0], yaw: 90}

synonyms: {kitchen: living_room, spare room: study, telly: tv, front hall: hall}
