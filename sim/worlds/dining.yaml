# A house of another shape: kitchen, dining room and living room in a row, the dining room between
# the other two; the bedroom runs along the north side with two doors (to the dining room and to
# the living room), so every room but the bathroom has two ways in; the bathroom opens off the
# bedroom. A cup on the free-standing dining table, a remote on a side table, a book on a shelf
# against a wall. Format: see sim/worlds/default.yaml.
rooms:
  kitchen:     {rect: [0.0, 0.0, 4.0, 4.0], floor: [0.62, 0.78, 0.86]}
  dining_room: {rect: [4.0, 0.0, 8.0, 4.0], floor: [0.82, 0.74, 0.60]}
  living_room: {rect: [8.0, 0.0, 12.5, 4.0], floor: [0.80, 0.72, 0.55]}
  bedroom:     {rect: [4.0, 4.0, 12.5, 7.5], floor: [0.78, 0.70, 0.86]}
  bathroom:    {rect: [0.0, 4.0, 4.0, 7.5], floor: [0.85, 0.90, 0.92]}

doors:
  - {id: kitchen, between: [dining_room, kitchen], at: [4.0, 2.0], width: 1.0, open: true}
  - {id: living_room, between: [dining_room, living_room], at: [8.0, 1.6], width: 1.0, open: true}
  - {id: bedroom, between: [dining_room, bedroom], at: [6.0, 4.0], width: 0.9, open: true}
  - {id: bedroom_side, between: [living_room, bedroom], at: [10.8, 4.0], width: 0.9, open: true}
  - {id: bathroom, between: [bedroom, bathroom], at: [4.0, 5.2], width: 0.8, open: true}

furniture:
  - {id: kitchen_counter, room: kitchen, rect: [0.05, 0.4, 0.65, 3.6], height: 0.9, color: [0.55, 0.45, 0.35]}
  - {id: fridge, room: kitchen, rect: [3.0, 0.05, 3.7, 0.7], height: 1.8, color: [0.92, 0.92, 0.95]}
  - {id: dining_table, room: dining_room, rect: [5.4, 1.4, 6.6, 2.4], height: 0.75, color: [0.62, 0.42, 0.26]}
  - {id: sideboard, room: dining_room, rect: [4.6, 0.05, 6.4, 0.5], height: 0.85, color: [0.45, 0.30, 0.18]}
  - {id: sofa, room: living_room, rect: [10.0, 0.1, 12.2, 0.9], height: 0.45, color: [0.25, 0.35, 0.65]}
  - {id: side_table, room: living_room, rect: [12.0, 1.6, 12.45, 2.1], height: 0.55, color: [0.55, 0.38, 0.22]}
  - {id: bookshelf, room: living_room, rect: [8.6, 3.55, 9.8, 3.95], height: 0.8, color: [0.45, 0.30, 0.18]}
  - {id: bed, room: bedroom, rect: [8.0, 5.4, 10.0, 7.45], height: 0.5, color: [0.85, 0.85, 0.70]}
  - {id: dresser, room: bedroom, rect: [5.0, 7.0, 6.2, 7.45], height: 0.8, color: [0.60, 0.45, 0.30]}
  - {id: washbasin, room: bathroom, rect: [0.05, 6.6, 0.6, 7.45], height: 0.85, color: [0.95, 0.95, 0.97]}

places:
  - {id: wastebasket, kind: wastebasket, room: kitchen, position: [3.6, 3.6], size: [0.4, 0.4, 0.35]}
  - {id: plant, kind: plant, room: living_room, position: [12.2, 3.7], size: [0.3, 0.3, 0.35]}

objects:
  - {id: coke_can, kind: coke, state: can, shape: cylinder, on: kitchen_counter, position: [0.35, 2.6], size: [0.033, 0.06], mass: 0.35, color: [0.85, 0.05, 0.05]}
  - {id: water_bottle, kind: water, state: bottle, shape: cylinder, on: sideboard, position: [5.0, 0.28], size: [0.035, 0.1], mass: 0.5, color: [0.30, 0.60, 1.00]}
  - {id: watering_can, kind: watering_can, state: can, shape: cylinder, on: kitchen_counter, position: [0.35, 1.2], size: [0.05, 0.09], mass: 0.6, water: 1.0, color: [0.10, 0.65, 0.30]}
  - {id: cup, kind: cup, state: cup, shape: cylinder, on: dining_table, position: [6.0, 1.9], size: [0.04, 0.05], mass: 0.2, color: [0.95, 0.95, 0.95]}
  - {id: book, kind: book, state: box, shape: box, on: bookshelf, position: [9.2, 3.75], size: [0.08, 0.03, 0.1], mass: 0.4, color: [0.95, 0.75, 0.10]}
  - {id: remote, kind: remote, state: box, shape: box, on: side_table, position: [12.22, 1.85], size: [0.025, 0.08, 0.0125], mass: 0.15, color: [0.10, 0.10, 0.12]}
  - {id: chair, kind: chair, state: box, shape: box, room: dining_room, position: [7.45, 0.5], size: [0.2, 0.2, 0.23], mass: 3.0, color: [0.60, 0.40, 0.25]}

people:
  father: {room: living_room, position: [10.5, 2.2], yaw: 180}
  grandmother: {room: dining_room, position: [7.3, 3.4], yaw: 180}
  son: {room: bedroom, position: [6.8, 5.8], yaw: -90}
  daughter: {room: kitchen, position: [2.0, 2.0], yaw: 0}

robot: {position: [5.0, 3.2], yaw: 0}
