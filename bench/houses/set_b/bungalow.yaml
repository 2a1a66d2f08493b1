# Our family bungalow: a front hall opens into a corridor that runs east and turns north into the bedroom wing.
description: a family bungalow with an L-shaped corridor, a kitchen with a utility room behind it and two bedrooms

rooms:
  hall:             {rect: [0.0, 2.5, 2.5, 6.0], floor: [0.70, 0.66, 0.60]}
  corridor:         {rect: [2.5, 4.0, 9.0, 5.2], floor: [0.75, 0.70, 0.62]}
  bedroom_corridor: {rect: [7.8, 5.2, 9.0, 10.0], floor: [0.75, 0.70, 0.62]}
  living_room:      {rect: [2.5, 0.0, 6.5, 4.0], floor: [0.80, 0.72, 0.55]}
  kitchen:          {rect: [6.5, 0.0, 10.5, 4.0], floor: [0.62, 0.78, 0.86]}
  utility_room:     {rect: [10.5, 0.0, 12.5, 4.0], floor: [0.70, 0.75, 0.75]}
  bathroom:         {rect: [2.5, 5.2, 4.5, 8.0], floor: [0.85, 0.90, 0.95]}
  kids_bedroom:     {rect: [4.5, 5.2, 7.8, 10.0], floor: [0.86, 0.78, 0.70]}
  master_bedroom:   {rect: [9.0, 4.0, 12.5, 9.0], floor: [0.78, 0.70, 0.86]}

doors:
  - {id: hall, between: [hall, corridor], at: [2.5, 4.6], width: 1.0, open: true}
  - {id: living_room, between: [corridor, living_room], at: [4.5, 4.0], width: 1.0, open: true}
  - {id: kitchen, between: [corridor, kitchen], at: [7.6, 4.0], width: 0.9, open: true}
  - {id: utility_room, between: [kitchen, utility_room], at: [10.5, 2.0], width: 0.9, open: false}
  - {id: bathroom, between: [corridor, bathroom], at: [3.5, 5.2], width: 0.9, open: false}
  - {id: bedroom_corridor, between: [corridor, bedroom_corridor], at: [8.4, 5.2], width: 1.1, open: true}
  - {id: kids_bedroom, between: [bedroom_corridor, kids_bedroom], at: [7.8, 7.5], width: 0.9, open: true}
  - {id: master_bedroom, between: [bedroom_corridor, master_bedroom], at: [9.0, 8.0], width: 0.9, open: false}

furniture:
  # hall
  - {id: shoe_cabinet, room: hall, rect: [0.0, 2.6, 0.4, 3.6], height: 1.0, color: [0.55, 0.40, 0.25]}
  # living room
  - {id: sofa, room: living_room, rect: [2.7, 0.2, 4.7, 1.1], height: 0.45, color: [0.30, 0.35, 0.55]}
  - {id: armchair, room: living_room, rect: [4.9, 0.2, 5.6, 0.9], height: 0.45, color: [0.50, 0.30, 0.30]}
  - {id: coffee_table, room: living_room, rect: [3.2, 1.6, 4.2, 2.2], height: 0.45, color: [0.55, 0.40, 0.25]}
  - {id: tv_unit, room: living_room, rect: [5.9, 0.8, 6.5, 2.6], height: 0.55, color: [0.20, 0.20, 0.20]}
  - {id: bookshelf, room: living_room, rect: [2.5, 2.6, 2.9, 3.9], height: 1.8, color: [0.60, 0.45, 0.30]}
  # kitchen
  - {id: kitchen_counter, room: kitchen, rect: [6.5, 0.0, 9.8, 0.6], height: 0.9, color: [0.85, 0.85, 0.80]}
  - {id: fridge, room: kitchen, rect: [6.5, 1.0, 7.1, 1.7], height: 1.8, color: [0.90, 0.90, 0.92]}
  - {id: kitchen_island, room: kitchen, rect: [7.6, 1.6, 9.0, 2.4], height: 0.9, color: [0.70, 0.60, 0.50]}
  # utility room
  - {id: washing_machine, room: utility_room, rect: [11.9, 0.0, 12.5, 0.6], height: 0.85, color: [0.95, 0.95, 0.95]}
  - {id: utility_shelf, room: utility_room, rect: [12.1, 1.0, 12.5, 3.0], height: 1.6, color: [0.60, 0.60, 0.60]}
  # bathroom
  - {id: bathtub, room: bathroom, rect: [2.5, 7.2, 4.5, 8.0], height: 0.55, color: [0.95, 0.95, 0.95]}
  - {id: washbasin, room: bathroom, rect: [3.9, 6.3, 4.5, 6.9], height: 0.85, color: [0.95, 0.95, 0.95]}
  - {id: toilet, room: bathroom, rect: [2.5, 6.4, 3.0, 6.9], height: 0.4, color: [0.95, 0.95, 0.95]}
  # kids' bedroom
  - {id: desk, room: kids_bedroom, rect: [4.6, 5.2, 6.0, 5.8], height: 0.75, color: [0.65, 0.50, 0.35]}
  - {id: kids_wardrobe, room: kids_bedroom, rect: [4.5, 6.2, 5.1, 7.6], height: 2.0, color: [0.70, 0.55, 0.40]}
  - {id: kids_bed, room: kids_bedroom, rect: [4.5, 8.0, 5.5, 10.0], height: 0.5, color: [0.40, 0.60, 0.80]}
  - {id: bedside_table, room: kids_bedroom, rect: [5.6, 9.4, 6.1, 9.9], height: 0.5, color: [0.65, 0.50, 0.35]}
  # master bedroom
  - {id: double_bed, room: master_bedroom, rect: [10.5, 5.8, 12.5, 7.4], height: 0.5, color: [0.80, 0.75, 0.70]}
  - {id: nightstand, room: master_bedroom, rect: [12.0, 7.5, 12.5, 8.0], height: 0.55, color: [0.50, 0.35, 0.20]}
  - {id: mothers_nightstand, room: master_bedroom, rect: [12.0, 5.2, 12.5, 5.7], height: 0.55, color: [0.50, 0.35, 0.20]}
  - {id: wardrobe, room: master_bedroom, rect: [10.2, 8.4, 12.0, 9.0], height: 2.0, color: [0.55, 0.40, 0.25]}

places:
  - {id: wastebasket, kind: wastebasket, room: kitchen, position: [9.4, 3.7], size: [0.4, 0.4, 0.35]}
  - {id: plant, kind: plant, room: living_room, position: [6.2, 3.2], size: [0.3, 0.3, 0.5]}

objects:
  - {id: remote, kind: remote, state: box, shape: box, on: coffee_table, position: [3.7, 1.9], size: [0.02, 0.07, 0.0125]}
  - {id: book, kind: book, state: box, shape: box, on: nightstand, position: [12.25, 7.75], size: [0.03, 0.08, 0.1]}
  - {id: cup, kind: cup, state: cup, shape: cylinder, on: kitchen_island, position: [8.0, 2.0], size: [0.04, 0.05]}
  - {id: coke_can, kind: coke, state: can, shape: cylinder, on: kitchen_counter, position: [9.3, 0.3], size: [0.033, 0.06], mass: 0.35, color: [0.8, 0.1, 0.1]}
  - {id: water_bottle, kind: water, state: bottle, shape: cylinder, on: kitchen_island, position: [8.6, 2.1], size: [0.035, 0.12], mass: 0.6}
  - {id: mug, kind: mug, state: cup, shape: cylinder, on: desk, position: [5.5, 5.5], size: [0.045, 0.05], color: [0.2, 0.5, 0.3]}
  - {id: phone, kind: phone, state: box, shape: box, on: bedside_table, position: [5.85, 9.65], size: [0.035, 0.075, 0.005], mass: 0.2}
  - {id: glasses_case, kind: glasses_case, state: box, shape: box, on: shoe_cabinet, position: [0.2, 3.1], size: [0.035, 0.08, 0.025], mass: 0.1}
  - {id: hairbrush, kind: hairbrush, state: box, shape: box, on: washbasin, position: [4.2, 6.6], size: [0.03, 0.1, 0.02], mass: 0.1}
  - {id: watering_can, kind: watering_can, state: can, shape: cylinder, room: utility_room, position: [11.5, 3.5], size: [0.07, 0.12], mass: 1.0, water: 0.8, color: [0.2, 0.6, 0.3]}

people:
  father: {room: master_bedroom, position: [10.6, 5.0], yaw: 90}
  mother: {room: kitchen, position: [8.3, 1.0], yaw: -90}
  son: {room: living_room, position: [3.5, 2.6], yaw: 0}
  daughter: {room: kids_bedroom, position: [6.0, 8.8], yaw: 180}
  grandmother: {room: living_room, position: [4.7, 1.4], yaw: 90}

robot: {position: [1.4, 3.2], yaw: 0}

synonyms: {loo: bathroom, laundry room: utility_room, island: kitchen_island, telly unit: tv_unit, granny: grandmother}
