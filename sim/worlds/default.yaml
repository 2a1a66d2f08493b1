# The default IDRO house: three rooms, two hinged doors, furniture, objects and people.
# The world format is docs/houses.md (coordinates in metres, x east, y north; yaw in degrees);
# sim/worldspec.py checks the values, `idro worlds validate` the layout, sim/house.py builds MJCF.
description: the paper's house, a can of coke in the kitchen, the father and the son in the bedroom
rooms:
  living_room: {rect: [0.0, 0.0, 5.0, 4.5], floor: [0.80, 0.72, 0.55]}
  kitchen:     {rect: [5.0, 0.0, 9.0, 4.5], floor: [0.62, 0.78, 0.86]}
  bedroom:     {rect: [0.0, 4.5, 5.0, 8.0], floor: [0.78, 0.70, 0.86]}

doors:
  - {id: bedroom, between: [living_room, bedroom], at: [3.75, 4.5], width: 1.1, open: true, stuck: false}
  - {id: kitchen, between: [living_room, kitchen], at: [5.0, 2.35], width: 1.1, open: true, stuck: false}

furniture:
  - {id: kitchen_counter, room: kitchen, rect: [8.4, 0.4, 9.0, 3.6], height: 0.9, color: [0.55, 0.45, 0.35]}
  - {id: kitchen_table, room: kitchen, rect: [6.2, 3.2, 7.2, 4.0], height: 0.75, color: [0.70, 0.52, 0.30]}
  - {id: fridge, room: kitchen, rect: [8.3, 3.75, 9.0, 4.5], height: 1.8, color: [0.92, 0.92, 0.95]}
  - {id: sofa, room: living_room, rect: [0.3, 0.1, 2.3, 0.9], height: 0.45, color: [0.25, 0.35, 0.65]}
  - {id: coffee_table, room: living_room, rect: [2.2, 2.2, 3.0, 2.8], height: 0.45, color: [0.55, 0.38, 0.22]}
  - {id: shelf, room: living_room, rect: [0.1, 3.0, 0.5, 4.2], height: 0.8, color: [0.45, 0.30, 0.18]}
  - {id: bed, room: bedroom, rect: [0.2, 6.0, 2.2, 7.9], height: 0.5, color: [0.85, 0.85, 0.70]}

places:
  - {id: wastebasket, kind: wastebasket, room: living_room, position: [4.3, 0.6], size: [0.4, 0.4, 0.35]}
  - {id: plant, kind: plant, room: living_room, position: [0.6, 2.0], size: [0.3, 0.3, 0.35]}

objects:
  - {id: coke_can, kind: coke, state: can, shape: cylinder, on: kitchen_counter, position: [8.6, 2.35], size: [0.033, 0.06], mass: 0.35, color: [0.85, 0.05, 0.05]}
  - {id: cup, kind: cup, state: cup, shape: cylinder, on: kitchen_table, position: [6.5, 3.4], size: [0.04, 0.05], mass: 0.2, color: [0.95, 0.95, 0.95]}
  - {id: water_bottle, kind: water, state: bottle, shape: cylinder, on: kitchen_counter, position: [8.6, 1.0], size: [0.035, 0.1], mass: 0.5, color: [0.30, 0.60, 1.00]}
  - {id: watering_can, kind: watering_can, state: can, shape: cylinder, on: kitchen_counter, position: [8.6, 3.1], size: [0.05, 0.09], mass: 0.6, water: 1.0, color: [0.10, 0.65, 0.30]}
  - {id: book, kind: book, state: box, shape: box, on: coffee_table, position: [2.6, 2.5], size: [0.03, 0.08, 0.1], mass: 0.4, color: [0.95, 0.75, 0.10]}
  # the chair stands clear of every door's swing (tests/test_sim_world.py): at [3.6, 3.4] it stopped the
  # bedroom door opening into the living room, trapping whoever closed it from the bedroom
  - {id: chair, kind: chair, state: box, shape: box, room: living_room, position: [3.6, 3.0], size: [0.2, 0.2, 0.23], mass: 3.0, color: [0.60, 0.40, 0.25]}

people:
  father: {room: bedroom, position: [3.75, 6.7], yaw: -90}
  son: {room: bedroom, position: [4.5, 7.4], yaw: 180}   # the paper's 20-year-old user

robot: {position: [4.4, 2.35], yaw: 0}
