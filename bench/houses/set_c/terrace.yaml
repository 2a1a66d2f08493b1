# A narrow terraced house: rooms in a row off a long corridor, kitchen across the back,
# bathroom in the back extension reached through the kitchen.
description: a narrow terraced house with a long corridor, a through front room and a bathroom off the kitchen
rooms:
  hallway:     {rect: [3.8, 0.0, 5.0, 11.0], floor: [0.70, 0.62, 0.52]}
  living_room: {rect: [0.0, 0.0, 3.8, 4.2], floor: [0.80, 0.72, 0.55]}
  dining_room: {rect: [0.0, 4.2, 3.8, 7.6], floor: [0.76, 0.66, 0.50]}
  bedroom:     {rect: [0.0, 7.6, 3.8, 11.0], floor: [0.78, 0.70, 0.86]}
  kitchen:     {rect: [0.0, 11.0, 5.0, 14.0], floor: [0.62, 0.78, 0.86]}
  bathroom:    {rect: [0.0, 14.0, 3.0, 16.0], floor: [0.85, 0.90, 0.95]}

doors:
  - {id: living_room, between: [hallway, living_room], at: [3.8, 3.4], width: 0.9}
  - {id: dining_room, between: [hallway, dining_room], at: [3.8, 6.8], width: 0.9}
  - {id: middle_door, between: [living_room, dining_room], at: [0.8, 4.2], width: 0.9}
  - {id: bedroom, between: [hallway, bedroom], at: [3.8, 8.3], width: 0.9, open: false}
  - {id: kitchen, between: [hallway, kitchen], at: [4.4, 11.0], width: 0.9}
  - {id: bathroom, between: [kitchen, bathroom], at: [2.2, 14.0], width: 0.8, open: false}

furniture:
  # hallway
  - {id: shoe_rack, room: hallway, rect: [4.65, 0.1, 4.95, 1.0], height: 0.5, color: [0.45, 0.3, 0.2]}
  # front room
  - {id: sofa, room: living_room, rect: [0.05, 0.6, 0.95, 2.8], height: 0.45, color: [0.3, 0.4, 0.6]}
  - {id: coffee_table, room: living_room, rect: [1.4, 1.3, 2.2, 1.9], height: 0.42, color: [0.55, 0.4, 0.25]}
  - {id: tv_stand, room: living_room, rect: [3.35, 0.4, 3.75, 1.6], height: 0.55}
  - {id: bookcase, room: living_room, rect: [1.2, 0.05, 2.8, 0.35], height: 0.8, color: [0.5, 0.35, 0.2]}
  # dining room
  - {id: dining_table, room: dining_room, rect: [0.9, 5.3, 2.3, 6.3], height: 0.75, color: [0.5, 0.33, 0.2]}
  - {id: sideboard, room: dining_room, rect: [0.3, 7.15, 2.3, 7.55], height: 0.85}
  # bedroom
  - {id: bed, room: bedroom, rect: [0.05, 8.6, 2.05, 10.2], height: 0.5, color: [0.9, 0.9, 0.95]}
  - {id: nightstand, room: bedroom, rect: [0.05, 10.45, 0.5, 10.95], height: 0.55}
  - {id: chest_of_drawers, room: bedroom, rect: [1.0, 7.65, 2.2, 8.1], height: 0.9}
  - {id: wardrobe, room: bedroom, rect: [3.2, 9.8, 3.75, 10.95], height: 2.0}
  # kitchen
  - {id: counter, room: kitchen, rect: [0.05, 11.2, 0.65, 13.2], height: 0.9, color: [0.9, 0.9, 0.88]}
  - {id: kitchen_table, room: kitchen, rect: [1.6, 12.0, 2.6, 12.8], height: 0.75}
  - {id: cooker, room: kitchen, rect: [3.5, 13.35, 4.2, 13.95], height: 0.9}
  - {id: fridge, room: kitchen, rect: [4.3, 13.3, 4.95, 13.95], height: 1.8, color: [0.95, 0.95, 0.95]}
  # bathroom
  - {id: bathtub, room: bathroom, rect: [0.05, 15.25, 1.75, 15.95], height: 0.55}
  - {id: toilet, room: bathroom, rect: [2.4, 15.3, 2.95, 15.95], height: 0.42}
  - {id: washbasin, room: bathroom, rect: [0.05, 14.1, 0.55, 14.7], height: 0.85}

places:
  - {id: wastebasket, kind: wastebasket, room: kitchen, position: [0.95, 11.3], size: [0.4, 0.4, 0.35]}
  - {id: plant, kind: plant, room: living_room, position: [0.3, 0.3], size: [0.3, 0.3, 0.5]}

objects:
  - {id: remote, kind: remote, state: box, shape: box, on: coffee_table, position: [1.8, 1.6], size: [0.02, 0.07, 0.0125]}
  - {id: photo_album, kind: photo_album, state: box, shape: box, on: bookcase, position: [2.2, 0.2], size: [0.12, 0.1, 0.02]}
  - {id: apple, kind: apple, shape: sphere, on: dining_table, position: [1.4, 5.9], size: [0.04], mass: 0.2, color: [0.8, 0.1, 0.1]}
  - {id: book, kind: book, state: box, shape: box, on: nightstand, position: [0.25, 10.75], size: [0.03, 0.08, 0.1]}
  - {id: mug, kind: cup, state: cup, shape: cylinder, on: kitchen_table, position: [2.1, 12.4], size: [0.04, 0.05], hot: true}
  - {id: coke_can, kind: coke, state: can, shape: cylinder, on: counter, position: [0.35, 12.6], size: [0.033, 0.06], mass: 0.35}
  - {id: watering_can, kind: watering_can, shape: cylinder, on: counter, position: [0.35, 11.6], size: [0.07, 0.1], mass: 1.2, water: 0.7}
  - {id: keys, kind: keys, state: box, shape: box, on: shoe_rack, position: [4.8, 0.5], size: [0.03, 0.04, 0.01], mass: 0.1}
  - {id: toothbrush_mug, kind: toothbrush_mug, state: cup, shape: cylinder, on: washbasin, position: [0.3, 14.4], size: [0.035, 0.05]}

people:
  father: {room: living_room, position: [2.4, 2.6], yaw: 180}
  grandmother: {room: dining_room, position: [2.7, 5.0], yaw: 180}
  daughter: {room: bedroom, position: [2.6, 10.4], yaw: 180}
  mother: {room: kitchen, position: [3.2, 12.4], yaw: 180}

robot: {position: [4.4, 5.1], yaw: 90}

synonyms: {front room: living_room, back room: dining_room, passage: hallway, telly stand: tv_stand}
