# An L-shaped flat: the south wing (kitchen, hallway, living room) and the west wing
# (study, bathroom, bedroom) meet at the hallway; a passage runs up the west wing.
description: an L-shaped flat with a study that doubles as a guest room, a passage and a closed bathroom
rooms:
  kitchen:     {rect: [0.0, 0.0, 5.0, 3.0], floor: [0.62, 0.78, 0.86]}
  hallway:     {rect: [0.0, 3.0, 5.0, 4.5], floor: [0.55, 0.55, 0.60]}
  living_room: {rect: [5.0, 0.0, 11.0, 4.5], floor: [0.80, 0.72, 0.55]}
  study:       {rect: [0.0, 4.5, 3.6, 7.2], floor: [0.70, 0.65, 0.55]}
  passage:     {rect: [3.6, 4.5, 5.0, 9.5], floor: [0.55, 0.55, 0.60]}
  bathroom:    {rect: [0.0, 7.2, 3.6, 9.5], floor: [0.85, 0.90, 0.95]}
  bedroom:     {rect: [0.0, 9.5, 5.0, 12.5], floor: [0.78, 0.70, 0.86]}

doors:
  - {id: kitchen, between: [hallway, kitchen], at: [1.2, 3.0], width: 0.9}
  - {id: living_room, between: [hallway, living_room], at: [5.0, 3.75], width: 1.0}
  - {id: serving_door, between: [kitchen, living_room], at: [5.0, 1.2], width: 0.9}
  - {id: passage, between: [hallway, passage], at: [4.3, 4.5], width: 0.9}
  - {id: study, between: [passage, study], at: [3.6, 6.2], width: 0.9}
  - {id: bathroom, between: [passage, bathroom], at: [3.6, 8.3], width: 0.8, open: false}
  - {id: bedroom, between: [passage, bedroom], at: [4.3, 9.5], width: 0.9}

furniture:
  # kitchen
  - {id: counter, room: kitchen, rect: [0.05, 0.05, 3.8, 0.65], height: 0.9, color: [0.9, 0.9, 0.88]}
  - {id: fridge, room: kitchen, rect: [0.05, 0.75, 0.75, 1.45], height: 1.8, color: [0.95, 0.95, 0.95]}
  - {id: breakfast_table, room: kitchen, rect: [2.0, 1.3, 3.0, 1.9], height: 0.75}
  # living room
  - {id: sofa, room: living_room, rect: [7.0, 3.55, 9.2, 4.45], height: 0.45, color: [0.6, 0.3, 0.3]}
  - {id: coffee_table, room: living_room, rect: [7.5, 2.3, 8.7, 2.9], height: 0.4}
  - {id: tv_stand, room: living_room, rect: [7.3, 0.05, 8.9, 0.45], height: 0.5}
  - {id: armchair, room: living_room, rect: [10.1, 2.0, 10.95, 2.85], height: 0.45, color: [0.3, 0.4, 0.5]}
  - {id: low_bookcase, room: living_room, rect: [10.55, 0.05, 10.95, 1.5], height: 0.8}
  # study
  - {id: desk, room: study, rect: [0.05, 5.2, 0.75, 6.6], height: 0.75, color: [0.5, 0.35, 0.2]}
  - {id: sofa_bed, room: study, rect: [0.8, 4.55, 2.6, 5.4], height: 0.45, color: [0.4, 0.5, 0.4]}
  - {id: bookshelf, room: study, rect: [0.5, 6.8, 2.2, 7.15], height: 1.8}
  # bathroom
  - {id: bathtub, room: bathroom, rect: [0.05, 7.25, 0.8, 9.0], height: 0.55}
  - {id: washbasin, room: bathroom, rect: [1.0, 7.25, 1.7, 7.7], height: 0.85}
  - {id: toilet, room: bathroom, rect: [1.2, 8.9, 1.7, 9.45], height: 0.42}
  # bedroom
  - {id: bed, room: bedroom, rect: [1.2, 10.45, 2.8, 12.45], height: 0.5, color: [0.9, 0.9, 0.95]}
  - {id: nightstand, room: bedroom, rect: [0.6, 11.95, 1.1, 12.45], height: 0.55}
  - {id: bedside_table, room: bedroom, rect: [2.9, 11.95, 3.4, 12.45], height: 0.55}
  - {id: wardrobe, room: bedroom, rect: [0.05, 9.55, 0.65, 11.0], height: 2.0}
  - {id: chest_of_drawers, room: bedroom, rect: [4.45, 11.0, 4.95, 12.3], height: 0.9}

places:
  - {id: wastebasket, kind: wastebasket, room: kitchen, position: [3.7, 2.6], size: [0.4, 0.4, 0.4]}
  - {id: paper_bin, kind: wastebasket, room: study, position: [0.95, 6.6], size: [0.3, 0.3, 0.3]}
  - {id: plant, kind: plant, room: living_room, position: [10.7, 4.2], size: [0.3, 0.3, 0.7]}

objects:
  - {id: watering_can, kind: watering_can, shape: cylinder, on: counter, position: [3.4, 0.35], size: [0.07, 0.1], mass: 1.2, water: 0.9}
  - {id: mug, kind: cup, state: cup, shape: cylinder, on: breakfast_table, position: [2.5, 1.6], size: [0.04, 0.05], hot: true}
  - {id: remote, kind: remote, state: box, shape: box, on: coffee_table, position: [8.1, 2.6], size: [0.02, 0.07, 0.0125]}
  - {id: candle, kind: candle, shape: cylinder, on: low_bookcase, position: [10.75, 0.4], size: [0.04, 0.06], mass: 0.3}
  - {id: laptop, kind: laptop, state: box, shape: box, on: desk, position: [0.4, 5.9], size: [0.11, 0.16, 0.01], mass: 1.5}
  - {id: stapler, kind: stapler, state: box, shape: box, on: desk, position: [0.4, 6.4], size: [0.07, 0.02, 0.025], mass: 0.3}
  - {id: shampoo, kind: shampoo, state: bottle, shape: cylinder, on: bathtub, position: [0.4, 8.8], size: [0.03, 0.09], mass: 0.4}
  - {id: book, kind: book, state: box, shape: box, on: nightstand, position: [0.85, 12.2], size: [0.03, 0.08, 0.1]}
  - {id: glasses, kind: glasses, state: case, shape: box, on: bedside_table, position: [3.15, 12.2], size: [0.08, 0.03, 0.02], mass: 0.1}

people:
  father: {room: study, position: [1.4, 5.95], yaw: 180}
  mother: {room: kitchen, position: [3.3, 1.6], yaw: 180}
  guest: {room: living_room, position: [9.4, 2.2], yaw: 180}

robot: {position: [3.0, 3.75], yaw: 0}

synonyms: {office: study, spare bed: sofa_bed, corridor: passage}
