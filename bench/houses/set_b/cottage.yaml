# Grandmother's small old cottage: rooms open into one another with no corridor, and the kitchen, back room and bedroom form a loop.
description: a small old cottage without a corridor, where the kitchen, the sewing room and the bedroom go round in a loop
rooms:
  living_room: {rect: [0.0, 0.0, 4.0, 3.5], floor: [0.72, 0.55, 0.38]}
  kitchen:     {rect: [4.0, 0.0, 7.0, 3.5], floor: [0.80, 0.78, 0.70]}
  bathroom:    {rect: [7.0, 0.0, 9.0, 2.0], floor: [0.85, 0.90, 0.95]}
  bedroom:     {rect: [0.0, 3.5, 3.0, 6.5], floor: [0.78, 0.70, 0.86]}
  sewing_room: {rect: [3.0, 3.5, 5.5, 6.0], floor: [0.70, 0.80, 0.65]}

doors:
  - {id: kitchen, between: [living_room, kitchen], at: [4.0, 2.2], width: 0.9, open: true}
  - {id: bedroom, between: [living_room, bedroom], at: [2.4, 3.5], width: 0.9, open: true}
  - {id: bathroom, between: [kitchen, bathroom], at: [7.0, 1.0], width: 0.8, open: false}
  - {id: sewing_room, between: [kitchen, sewing_room], at: [4.8, 3.5], width: 0.9, open: true}
  - {id: back_door, between: [sewing_room, bedroom], at: [3.0, 4.8], width: 0.9, open: false}

furniture:
  # front room
  - {id: sofa, room: living_room, rect: [0.2, 0.1, 2.2, 0.9], height: 0.45, color: [0.45, 0.25, 0.25]}
  - {id: coffee_table, room: living_room, rect: [0.8, 1.3, 1.8, 1.9], height: 0.45, color: [0.5, 0.35, 0.2]}
  - {id: tv_stand, room: living_room, rect: [0.1, 2.2, 0.5, 3.2], height: 0.6}
  - {id: window_shelf, room: living_room, rect: [2.6, 0.05, 3.8, 0.35], height: 0.9, color: [0.9, 0.9, 0.85]}
  # kitchen
  - {id: kitchen_table, room: kitchen, rect: [4.9, 0.5, 5.9, 1.3], height: 0.75, color: [0.6, 0.45, 0.3]}
  - {id: kitchen_counter, room: kitchen, rect: [6.4, 2.3, 7.0, 3.5], height: 0.9}
  # bathroom
  - {id: washbasin, room: bathroom, rect: [8.4, 1.2, 9.0, 1.9], height: 0.85}
  - {id: toilet, room: bathroom, rect: [8.4, 0.1, 9.0, 0.7], height: 0.45}
  # bedroom
  - {id: bed, room: bedroom, rect: [0.1, 4.6, 1.6, 6.4], height: 0.5}
  - {id: bedside_table, room: bedroom, rect: [1.7, 5.95, 2.1, 6.4], height: 0.55}
  - {id: dresser, room: bedroom, rect: [0.1, 3.6, 0.9, 4.1], height: 0.9, color: [0.55, 0.38, 0.22]}
  # back room
  - {id: workbench, room: sewing_room, rect: [4.0, 5.4, 5.5, 6.0], height: 0.8, color: [0.6, 0.5, 0.35]}

places:
  - {id: wastebasket, kind: wastebasket, room: kitchen, position: [4.3, 0.3], size: [0.4, 0.4, 0.35]}
  - {id: plant, kind: plant, room: living_room, position: [2.4, 0.6], size: [0.3, 0.3, 0.4]}

objects:
  - {id: remote, kind: remote, state: box, shape: box, on: coffee_table, position: [1.3, 1.6], size: [0.02, 0.07, 0.0125]}
  - {id: cup, kind: cup, state: cup, shape: cylinder, on: kitchen_table, position: [5.4, 0.9], size: [0.04, 0.05]}
  - {id: coke_can, kind: coke, state: can, shape: cylinder, on: kitchen_counter, position: [6.7, 2.9], size: [0.033, 0.06], mass: 0.35}
  - {id: water_bottle, kind: water, state: bottle, shape: cylinder, on: bedside_table, position: [1.9, 6.2], size: [0.035, 0.11], mass: 0.55}
  - {id: book, kind: book, state: box, shape: box, on: dresser, position: [0.5, 3.85], size: [0.03, 0.08, 0.1]}
  - {id: watering_can, kind: watering_can, shape: cylinder, on: window_shelf, position: [3.2, 0.2], size: [0.07, 0.1], mass: 0.8, water: 0.5, color: [0.2, 0.5, 0.3]}
  - {id: pincushion, kind: pincushion, state: box, shape: cylinder, on: workbench, position: [4.4, 5.7], size: [0.04, 0.02], mass: 0.05, color: [0.8, 0.2, 0.2]}
  - {id: yarn_ball, kind: yarn, state: ball, shape: sphere, on: workbench, position: [5.0, 5.7], size: [0.05], mass: 0.1, color: [0.3, 0.3, 0.8]}

people:
  grandmother: {room: sewing_room, position: [4.6, 4.9], yaw: 90}
  mother: {room: kitchen, position: [5.4, 2.2], yaw: 0}
  son: {room: living_room, position: [1.3, 2.5], yaw: 180}

robot: {position: [3.0, 1.2], yaw: 90}

synonyms: {front room: living_room, back room: sewing_room, hobby room: sewing_room, gran: grandmother, sill shelf: window_shelf, ball of wool: yarn}
