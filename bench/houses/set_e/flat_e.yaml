# Flat E: an 8.5 m x 8.6 m family flat whose long east-west hallway has every room opening off it
# (living room, kitchen, bathroom, bedroom, kids' room), with a second door joining living room and kitchen.
description: a family flat off a long hallway, with a kitchen reached from the hallway and from the living room
rooms:
  hallway:     {rect: [0.0, 3.6, 8.5, 5.0], floor: [0.70, 0.62, 0.50]}
  living_room: {rect: [0.0, 0.0, 5.5, 3.6], floor: [0.80, 0.72, 0.55]}
  kitchen:     {rect: [5.5, 0.0, 8.5, 3.6], floor: [0.90, 0.88, 0.82]}
  bedroom:     {rect: [0.0, 5.0, 3.8, 8.6], floor: [0.78, 0.70, 0.86]}
  bathroom:    {rect: [3.8, 5.0, 6.0, 8.6], floor: [0.85, 0.90, 0.95]}
  kids_room:   {rect: [6.0, 5.0, 8.5, 8.6], floor: [0.75, 0.85, 0.70]}

doors:
  - {id: living_room, between: [hallway, living_room], at: [4.4, 3.6], width: 0.9}
  - {id: kitchen, between: [hallway, kitchen], at: [6.6, 3.6], width: 0.85}
  - {id: kitchen_side, between: [kitchen, living_room], at: [5.5, 2.2], width: 0.9}
  - {id: bedroom, between: [hallway, bedroom], at: [3.2, 5.0], width: 0.85}
  - {id: bathroom, between: [hallway, bathroom], at: [4.9, 5.0], width: 0.75, open: false}
  - {id: kids_room, between: [hallway, kids_room], at: [7.1, 5.0], width: 0.85, open: false}

furniture:
  # hallway
  - {id: shoe_cabinet, room: hallway, rect: [0.0, 4.6, 1.2, 5.0], height: 1.0, color: [0.85, 0.85, 0.80]}
  # living room
  - {id: sofa, room: living_room, rect: [1.2, 0.0, 3.4, 0.9], height: 0.45, color: [0.30, 0.35, 0.50]}
  - {id: coffee_table, room: living_room, rect: [1.7, 1.4, 2.9, 2.0], height: 0.42, color: [0.55, 0.40, 0.25]}
  - {id: tv_stand, room: living_room, rect: [1.3, 3.15, 3.0, 3.6], height: 0.55, color: [0.20, 0.20, 0.20]}
  - {id: bookshelf, room: living_room, rect: [0.0, 1.0, 0.35, 2.6], height: 1.8, color: [0.60, 0.45, 0.30]}
  - {id: side_table, room: living_room, rect: [3.5, 0.1, 3.9, 0.5], height: 0.55, color: [0.55, 0.40, 0.25]}
  - {id: armchair, room: living_room, rect: [4.0, 0.2, 4.9, 1.0], height: 0.45, color: [0.45, 0.25, 0.20]}
  # kitchen
  - {id: counter, room: kitchen, rect: [7.9, 0.0, 8.5, 2.8], height: 0.9, color: [0.90, 0.90, 0.90]}
  - {id: sink, room: kitchen, rect: [6.2, 0.0, 7.9, 0.6], height: 0.9, color: [0.85, 0.85, 0.88]}
  - {id: fridge, room: kitchen, rect: [7.9, 2.9, 8.5, 3.6], height: 1.8, color: [0.95, 0.95, 0.95]}
  - {id: kitchen_table, room: kitchen, rect: [6.45, 1.3, 7.25, 2.0], height: 0.75, color: [0.70, 0.55, 0.35]}
  # bedroom
  - {id: bed, room: bedroom, rect: [0.0, 6.3, 2.0, 7.9], height: 0.5, color: [0.90, 0.90, 0.95]}
  - {id: nightstand, room: bedroom, rect: [0.0, 7.95, 0.5, 8.4], height: 0.55, color: [0.50, 0.35, 0.20]}
  - {id: wardrobe, room: bedroom, rect: [2.2, 8.0, 3.8, 8.6], height: 2.0, color: [0.60, 0.50, 0.40]}
  - {id: dresser, room: bedroom, rect: [3.3, 6.2, 3.8, 7.4], height: 0.85, color: [0.50, 0.35, 0.20]}
  # bathroom
  - {id: bathtub, room: bathroom, rect: [4.3, 7.9, 6.0, 8.6], height: 0.55, color: [0.97, 0.97, 0.97]}
  - {id: washbasin, room: bathroom, rect: [3.8, 6.3, 4.3, 7.0], height: 0.85, color: [0.97, 0.97, 0.97]}
  - {id: toilet, room: bathroom, rect: [5.55, 6.0, 6.0, 6.7], height: 0.4, color: [0.97, 0.97, 0.97]}
  # kids' room
  - {id: kids_bed, room: kids_room, rect: [6.0, 7.7, 8.0, 8.6], height: 0.45, color: [0.40, 0.60, 0.85]}
  - {id: desk, room: kids_room, rect: [7.9, 6.0, 8.5, 7.2], height: 0.75, color: [0.85, 0.80, 0.70]}
  - {id: toy_shelf, room: kids_room, rect: [6.0, 6.1, 6.35, 7.4], height: 1.2, color: [0.90, 0.60, 0.30]}

places:
  - {id: wastebasket, kind: wastebasket, room: kitchen, position: [5.85, 0.3], size: [0.35, 0.35, 0.4]}
  - {id: plant, kind: plant, room: living_room, position: [0.3, 3.3], size: [0.35, 0.35, 0.6]}

objects:
  - {id: remote, kind: remote, state: box, shape: box, on: coffee_table, position: [2.0, 1.7], size: [0.02, 0.07, 0.0125]}
  - {id: book, kind: book, state: box, shape: box, on: side_table, position: [3.7, 0.3], size: [0.08, 0.11, 0.015], color: [0.70, 0.15, 0.15]}
  - {id: coke_can, kind: coke, state: can, shape: cylinder, on: counter, position: [8.2, 1.5], size: [0.033, 0.06], mass: 0.35, color: [0.80, 0.05, 0.05]}
  - {id: apple, kind: apple, state: sphere, shape: sphere, on: counter, position: [8.2, 0.6], size: [0.04], mass: 0.2, color: [0.75, 0.10, 0.10]}
  - {id: cup, kind: cup, state: cup, shape: cylinder, on: kitchen_table, position: [6.7, 1.6], size: [0.04, 0.05], color: [0.95, 0.95, 0.85]}
  - {id: kitchen_chair, kind: chair, state: box, shape: box, position: [6.85, 2.35], size: [0.22, 0.22, 0.45], mass: 5.0, color: [0.65, 0.50, 0.30]}
  - {id: water_bottle, kind: water, state: bottle, shape: cylinder, on: desk, position: [8.2, 7.0], size: [0.035, 0.12], mass: 0.55, color: [0.60, 0.80, 0.95]}
  - {id: desk_chair, kind: chair, state: box, shape: box, position: [7.5, 6.6], size: [0.22, 0.22, 0.45], mass: 5.0, color: [0.30, 0.30, 0.70]}
  - {id: reading_glasses, kind: glasses, state: box, shape: box, on: nightstand, position: [0.25, 8.05], size: [0.07, 0.025, 0.02], mass: 0.05}
  - {id: book_2, kind: book, state: box, shape: box, on: nightstand, position: [0.25, 8.25], size: [0.10, 0.07, 0.02], color: [0.15, 0.30, 0.60]}
  - {id: keys, kind: keys, state: box, shape: box, on: shoe_cabinet, position: [0.6, 4.8], size: [0.04, 0.03, 0.01], mass: 0.1}
  - {id: toothbrush_mug, kind: toothbrush_mug, state: cup, shape: cylinder, on: washbasin, position: [4.05, 6.9], size: [0.035, 0.05]}

people:
  father: {room: bedroom, position: [2.6, 7.0], yaw: 180}
  mother: {room: kitchen, position: [7.55, 2.45], yaw: 0}
  son: {room: kids_room, position: [6.9, 6.9], yaw: 0}
  grandmother: {room: living_room, position: [4.2, 1.8], yaw: 180}

robot: {position: [1.2, 4.1], yaw: 0}

synonyms: {playroom: kids_room, shoe rack: shoe_cabinet, telly stand: tv_stand}
