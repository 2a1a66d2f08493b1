# A flat: a hallway with five rooms off it. The kitchen has two ways in (from the hallway and
# from the living room); the bathroom door swings into the bathroom; a book on a nightstand in
# the bedroom's corner, a cup on a free-standing kitchen table, a TV remote (2.5 cm high) on the
# coffee table; the household spread over its rooms. Format: see sim/worlds/default.yaml.
rooms:
  hallway:     {rect: [3.5, 3.0, 5.5, 9.0], floor: [0.74, 0.70, 0.62]}
  living_room: {rect: [0.0, 0.0, 3.5, 5.0], floor: [0.80, 0.72, 0.55]}
  bedroom:     {rect: [0.0, 5.0, 3.5, 9.0], floor: [0.78, 0.70, 0.86]}
  kitchen:     {rect: [3.5, 0.0, 9.0, 3.0], floor: [0.62, 0.78, 0.86]}
  bathroom:    {rect: [5.5, 3.0, 9.0, 5.0], floor: [0.85, 0.90, 0.92]}
  study:       {rect: [5.5, 5.0, 9.0, 9.0], floor: [0.70, 0.80, 0.66]}

doors:
  - {id: living_room, between: [hallway, living_room], at: [3.5, 4.0], width: 0.9, open: true}
  - {id: bedroom, between: [hallway, bedroom], at: [3.5, 6.2], width: 0.9, open: true}
  - {id: kitchen, between: [hallway, kitchen], at: [4.5, 3.0], width: 0.9, open: true}
  - {id: pantry, between: [kitchen, living_room], at: [3.5, 1.5], width: 0.9, open: true}
  - {id: bathroom, between: [hallway, bathroom], at: [5.5, 4.1], width: 0.8, open: true}
  - {id: study, between: [hallway, study], at: [5.5, 7.0], width: 0.9, open: true}

furniture:
  - {id: sofa, room: living_room, rect: [0.2, 0.1, 2.2, 0.9], height: 0.45, color: [0.25, 0.35, 0.65]}
  - {id: coffee_table, room: living_room, rect: [1.0, 2.0, 1.8, 2.6], height: 0.45, color: [0.55, 0.38, 0.22]}
  - {id: tv_stand, room: living_room, rect: [0.05, 3.6, 0.5, 4.9], height: 0.55, color: [0.2, 0.2, 0.2]}
  - {id: bed, room: bedroom, rect: [0.3, 7.0, 2.1, 8.95], height: 0.5, color: [0.85, 0.85, 0.70]}
  - {id: nightstand, room: bedroom, rect: [3.0, 8.45, 3.45, 8.95], height: 0.55, color: [0.50, 0.35, 0.20]}
  - {id: kitchen_counter, room: kitchen, rect: [8.4, 0.1, 8.95, 2.9], height: 0.9, color: [0.55, 0.45, 0.35]}
  - {id: kitchen_table, room: kitchen, rect: [6.0, 1.0, 7.0, 1.8], height: 0.75, color: [0.70, 0.52, 0.30]}
  - {id: bathroom_cabinet, room: bathroom, rect: [8.4, 3.1, 8.95, 3.9], height: 0.85, color: [0.92, 0.92, 0.95]}
  - {id: bathtub, room: bathroom, rect: [7.2, 4.2, 8.95, 4.95], height: 0.55, color: [0.95, 0.95, 0.97]}
  - {id: desk, room: study, rect: [7.9, 7.9, 8.95, 8.95], height: 0.75, color: [0.45, 0.30, 0.18]}

places:
  - {id: wastebasket, kind: wastebasket, room: kitchen, position: [7.6, 0.35], size: [0.4, 0.4, 0.35]}
  - {id: plant, kind: plant, room: living_room, position: [0.5, 2.4], size: [0.3, 0.3, 0.35]}

objects:
  - {id: coke_can, kind: coke, state: can, shape: cylinder, on: kitchen_counter, position: [8.65, 1.9], size: [0.033, 0.06], mass: 0.35, color: [0.85, 0.05, 0.05]}
  - {id: water_bottle, kind: water, state: bottle, shape: cylinder, on: kitchen_counter, position: [8.65, 0.5], size: [0.035, 0.1], mass: 0.5, color: [0.30, 0.60, 1.00]}
  - {id: watering_can, kind: watering_can, state: can, shape: cylinder, on: kitchen_counter, position: [8.65, 1.2], size: [0.05, 0.09], mass: 0.6, water: 1.0, color: [0.10, 0.65, 0.30]}
  - {id: cup, kind: cup, state: cup, shape: cylinder, on: kitchen_table, position: [6.5, 1.4], size: [0.04, 0.05], mass: 0.2, color: [0.95, 0.95, 0.95]}
  - {id: book, kind: book, state: box, shape: box, on: nightstand, position: [3.22, 8.7], size: [0.03, 0.08, 0.1], mass: 0.4, color: [0.95, 0.75, 0.10]}
  - {id: remote, kind: remote, state: box, shape: box, on: coffee_table, position: [1.4, 2.3], size: [0.025, 0.08, 0.0125], mass: 0.15, color: [0.10, 0.10, 0.12]}
  - {id: chair, kind: chair, state: box, shape: box, room: study, position: [7.2, 6.2], size: [0.2, 0.2, 0.23], mass: 3.0, color: [0.60, 0.40, 0.25]}

people:
  father: {room: bedroom, position: [1.0, 6.0], yaw: 0}
  mother: {room: kitchen, position: [4.3, 0.6], yaw: 0}
  son: {room: study, position: [6.5, 8.2], yaw: 0}
  grandmother: {room: living_room, position: [2.2, 2.4], yaw: 90}

robot: {position: [4.5, 5.5], yaw: -90}
