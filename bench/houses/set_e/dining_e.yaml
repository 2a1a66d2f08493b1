# Dining E: a 12.4 m x 9 m single-storey house where the dining room sits between the kitchen and the
# living room (a door to each), with a back hallway to the bedroom, bathroom and study.
description: a house with a dining room between the kitchen and the living room, a bedroom, a study and a bathroom
rooms:
  kitchen:     {rect: [0.0, 0.0, 3.6, 4.0], floor: [0.88, 0.86, 0.80]}
  dining_room: {rect: [3.6, 0.0, 7.4, 4.0], floor: [0.72, 0.56, 0.40]}
  living_room: {rect: [7.4, 0.0, 12.4, 5.4], floor: [0.80, 0.72, 0.55]}
  hallway:     {rect: [0.0, 4.0, 7.4, 5.4], floor: [0.65, 0.60, 0.55]}
  bedroom:     {rect: [0.0, 5.4, 4.0, 9.0], floor: [0.78, 0.70, 0.86]}
  bathroom:    {rect: [4.0, 5.4, 6.4, 9.0], floor: [0.85, 0.90, 0.95]}
  study:       {rect: [6.4, 5.4, 9.4, 9.0], floor: [0.70, 0.78, 0.68]}

doors:
  - {id: kitchen, between: [dining_room, kitchen], at: [3.6, 2.0], width: 0.9}
  - {id: dining_room, between: [living_room, dining_room], at: [7.4, 2.0], width: 1.0}
  - {id: back_door, between: [hallway, kitchen], at: [2.6, 4.0], width: 0.85, open: false}
  - {id: living_room, between: [hallway, living_room], at: [7.4, 4.7], width: 0.9}
  - {id: bedroom, between: [hallway, bedroom], at: [2.5, 5.4], width: 0.85}
  - {id: bathroom, between: [hallway, bathroom], at: [5.0, 5.4], width: 0.8, open: false}
  - {id: study, between: [hallway, study], at: [6.9, 5.4], width: 0.8}

furniture:
  # kitchen
  - {id: counter, room: kitchen, rect: [0.0, 0.0, 0.6, 2.6], height: 0.9, color: [0.92, 0.92, 0.90]}
  - {id: stove, room: kitchen, rect: [0.6, 0.0, 1.3, 0.6], height: 0.9, color: [0.25, 0.25, 0.25]}
  - {id: sink, room: kitchen, rect: [1.3, 0.0, 2.6, 0.6], height: 0.9, color: [0.85, 0.85, 0.88]}
  - {id: fridge, room: kitchen, rect: [0.0, 3.2, 0.7, 4.0], height: 1.85, color: [0.95, 0.95, 0.95]}
  - {id: kitchen_island, room: kitchen, rect: [1.3, 1.5, 2.3, 2.4], height: 0.9, color: [0.60, 0.45, 0.30]}
  # dining room
  - {id: dining_table, room: dining_room, rect: [4.75, 1.5, 6.25, 2.4], height: 0.75, color: [0.50, 0.32, 0.18]}
  - {id: sideboard, room: dining_room, rect: [4.6, 0.0, 6.2, 0.45], height: 0.85, color: [0.40, 0.28, 0.18]}
  - {id: display_cabinet, room: dining_room, rect: [4.6, 3.6, 6.0, 4.0], height: 1.9, color: [0.45, 0.30, 0.20]}
  # living room
  - {id: sofa, room: living_room, rect: [9.0, 0.0, 11.2, 0.9], height: 0.45, color: [0.35, 0.45, 0.35]}
  - {id: coffee_table, room: living_room, rect: [9.5, 1.4, 10.7, 2.0], height: 0.4, color: [0.55, 0.40, 0.25]}
  - {id: tv_stand, room: living_room, rect: [9.0, 5.0, 10.8, 5.4], height: 0.5, color: [0.15, 0.15, 0.15]}
  - {id: armchair, room: living_room, rect: [11.5, 1.6, 12.4, 2.5], height: 0.45, color: [0.55, 0.30, 0.25]}
  - {id: bookshelf, room: living_room, rect: [12.05, 3.0, 12.4, 4.6], height: 1.9, color: [0.60, 0.45, 0.30]}
  - {id: side_table, room: living_room, rect: [11.6, 0.2, 12.1, 0.7], height: 0.55, color: [0.55, 0.40, 0.25]}
  # hallway
  - {id: hall_table, room: hallway, rect: [0.0, 4.1, 0.4, 5.3], height: 0.8, color: [0.50, 0.35, 0.25]}
  # bedroom
  - {id: bed, room: bedroom, rect: [0.0, 6.7, 2.0, 8.3], height: 0.5, color: [0.92, 0.90, 0.95]}
  - {id: nightstand, room: bedroom, rect: [0.0, 8.4, 0.45, 8.85], height: 0.55, color: [0.50, 0.35, 0.20]}
  - {id: dresser, room: bedroom, rect: [2.2, 8.55, 3.3, 9.0], height: 0.8, color: [0.50, 0.35, 0.20]}
  - {id: wardrobe, room: bedroom, rect: [3.4, 6.6, 4.0, 8.8], height: 2.0, color: [0.60, 0.50, 0.40]}
  # bathroom
  - {id: bathtub, room: bathroom, rect: [4.0, 8.3, 5.7, 9.0], height: 0.55, color: [0.97, 0.97, 0.97]}
  - {id: washbasin, room: bathroom, rect: [5.9, 6.8, 6.4, 7.5], height: 0.85, color: [0.97, 0.97, 0.97]}
  - {id: toilet, room: bathroom, rect: [4.0, 6.7, 4.5, 7.3], height: 0.4, color: [0.97, 0.97, 0.97]}
  - {id: washing_machine, room: bathroom, rect: [5.8, 7.7, 6.4, 8.3], height: 0.85, color: [0.90, 0.90, 0.92]}
  # study
  - {id: desk, room: study, rect: [8.8, 6.6, 9.4, 7.8], height: 0.75, color: [0.80, 0.75, 0.65]}
  - {id: sofa_bed, room: study, rect: [6.4, 8.1, 8.4, 9.0], height: 0.45, color: [0.50, 0.35, 0.45]}
  - {id: shelf, room: study, rect: [6.4, 6.5, 6.75, 7.9], height: 1.6, color: [0.70, 0.60, 0.45]}
  - {id: filing_cabinet, room: study, rect: [8.95, 5.5, 9.4, 6.2], height: 0.7, color: [0.60, 0.62, 0.65]}

places:
  - {id: wastebasket, kind: wastebasket, room: kitchen, position: [3.3, 0.3], size: [0.35, 0.35, 0.45]}
  - {id: plant, kind: plant, room: living_room, position: [12.1, 5.1], size: [0.4, 0.4, 0.8]}

objects:
  - {id: coke_can, kind: coke, state: can, shape: cylinder, on: counter, position: [0.3, 1.8], size: [0.033, 0.06], mass: 0.35, color: [0.80, 0.05, 0.05]}
  - {id: kettle, kind: kettle, shape: cylinder, on: counter, position: [0.3, 0.5], size: [0.08, 0.11], mass: 1.0, color: [0.75, 0.75, 0.78]}
  - {id: cup, kind: cup, state: cup, shape: cylinder, on: kitchen_island, position: [1.8, 2.0], size: [0.04, 0.05], color: [0.95, 0.90, 0.80]}
  - {id: water_bottle, kind: water, state: bottle, shape: cylinder, on: dining_table, position: [5.5, 1.95], size: [0.035, 0.12], mass: 0.55, color: [0.60, 0.80, 0.95]}
  - {id: plate, kind: plate, state: plate, shape: cylinder, on: dining_table, position: [5.0, 2.0], size: [0.12, 0.01], mass: 0.4}
  - {id: napkins, kind: napkins, state: box, shape: box, on: sideboard, position: [5.4, 0.22], size: [0.08, 0.08, 0.03], mass: 0.1}
  - {id: dining_chair, kind: chair, state: box, shape: box, position: [5.1, 1.1], size: [0.22, 0.22, 0.45], mass: 5.0, color: [0.45, 0.30, 0.18]}
  - {id: dining_chair_2, kind: chair, state: box, shape: box, position: [6.0, 2.75], size: [0.22, 0.22, 0.45], mass: 5.0, color: [0.45, 0.30, 0.18]}
  - {id: remote, kind: remote, state: box, shape: box, on: coffee_table, position: [10.3, 1.7], size: [0.02, 0.07, 0.0125]}
  - {id: book, kind: book, state: box, shape: box, on: side_table, position: [11.85, 0.45], size: [0.08, 0.11, 0.015], color: [0.20, 0.45, 0.25]}
  - {id: newspaper, kind: newspaper, state: box, shape: box, on: sofa, position: [10.6, 0.45], size: [0.15, 0.2, 0.01], mass: 0.2}
  - {id: keys, kind: keys, state: box, shape: box, on: hall_table, position: [0.2, 4.5], size: [0.03, 0.04, 0.01], mass: 0.1}
  - {id: alarm_clock, kind: alarm_clock, state: box, shape: box, on: nightstand, position: [0.22, 8.62], size: [0.06, 0.04, 0.05], mass: 0.3}
  - {id: hairbrush, kind: hairbrush, state: box, shape: box, on: dresser, position: [2.7, 8.8], size: [0.04, 0.11, 0.02], mass: 0.1}
  - {id: soap, kind: soap, state: box, shape: box, on: washbasin, position: [6.2, 7.3], size: [0.04, 0.03, 0.015], mass: 0.1}
  - {id: laptop, kind: laptop, state: box, shape: box, on: desk, position: [9.1, 7.3], size: [0.15, 0.11, 0.01], mass: 1.5, color: [0.30, 0.30, 0.32]}
  - {id: tea, kind: tea, state: cup, shape: cylinder, on: desk, position: [9.1, 6.85], size: [0.04, 0.05], hot: true}
  - {id: desk_chair, kind: chair, state: box, shape: box, position: [8.4, 7.2], size: [0.22, 0.22, 0.45], mass: 6.0, color: [0.20, 0.20, 0.25]}

people:
  father: {room: kitchen, position: [1.6, 2.95], yaw: -90}
  mother: {room: dining_room, position: [5.0, 3.1], yaw: -90}
  daughter: {room: living_room, position: [11.0, 3.5], yaw: 180}
  grandmother: {room: study, position: [7.6, 7.2], yaw: 0}

robot: {position: [10.0, 3.3], yaw: 180}

synonyms: {china cabinet: display_cabinet, hob: stove, island: kitchen_island, guest bed: sofa_bed}
