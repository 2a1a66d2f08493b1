# A single-storey farmhouse: a central hall, a big kitchen-diner with a door to the hall and
# a door to the sitting room, a utility room behind the kitchen, bedrooms and bathroom east.
description: a farmhouse with a big kitchen-diner, a utility room off the kitchen and a wood stove in the sitting room
rooms:
  living_room:   {rect: [0.0, 0.0, 6.0, 4.5], floor: [0.72, 0.58, 0.42]}
  kitchen_diner: {rect: [0.0, 4.5, 6.0, 10.0], floor: [0.70, 0.45, 0.35]}
  utility_room:  {rect: [0.0, 10.0, 3.0, 12.5], floor: [0.60, 0.60, 0.60]}
  hallway:       {rect: [6.0, 0.0, 8.0, 10.0], floor: [0.65, 0.50, 0.40]}
  bathroom:      {rect: [8.0, 0.0, 11.0, 3.0], floor: [0.85, 0.90, 0.95]}
  bedroom:       {rect: [8.0, 3.0, 12.0, 7.0], floor: [0.80, 0.75, 0.85]}
  small_bedroom: {rect: [8.0, 7.0, 12.0, 10.0], floor: [0.70, 0.80, 0.70]}

doors:
  - {id: living_room, between: [hallway, living_room], at: [6.0, 2.0], width: 1.0}
  - {id: kitchen, between: [hallway, kitchen_diner], at: [6.0, 6.0], width: 1.0}
  - {id: kitchen_side_door, between: [living_room, kitchen_diner], at: [1.5, 4.5], width: 1.0}
  - {id: utility_room, between: [kitchen_diner, utility_room], at: [1.5, 10.0], width: 0.9}
  - {id: bathroom, between: [hallway, bathroom], at: [8.0, 1.5], width: 0.9, open: false}
  - {id: bedroom, between: [hallway, bedroom], at: [8.0, 5.0], width: 0.9}
  - {id: small_bedroom, between: [hallway, small_bedroom], at: [8.0, 8.0], width: 0.9}

furniture:
  # sitting room
  - {id: sofa, room: living_room, rect: [1.0, 0.05, 3.4, 0.95], height: 0.45, color: [0.45, 0.25, 0.2]}
  - {id: armchair, room: living_room, rect: [0.1, 1.4, 0.9, 2.2], height: 0.45, color: [0.35, 0.45, 0.3]}
  - {id: coffee_table, room: living_room, rect: [1.6, 1.5, 2.8, 2.2], height: 0.4, color: [0.5, 0.35, 0.2]}
  - {id: wood_stove, room: living_room, rect: [0.05, 2.7, 0.65, 3.3], height: 0.8, color: [0.15, 0.15, 0.15]}
  - {id: tv_stand, room: living_room, rect: [3.4, 4.0, 4.8, 4.45], height: 0.55}
  - {id: bookcase, room: living_room, rect: [5.55, 3.7, 5.95, 4.45], height: 1.0}
  # kitchen-diner
  - {id: dining_table, room: kitchen_diner, rect: [1.5, 6.4, 3.5, 7.4], height: 0.76, color: [0.55, 0.4, 0.25]}
  - {id: dresser, room: kitchen_diner, rect: [0.05, 6.2, 0.5, 8.0], height: 1.9, color: [0.4, 0.3, 0.2]}
  - {id: worktop, room: kitchen_diner, rect: [3.0, 9.4, 5.95, 9.95], height: 0.9, color: [0.9, 0.88, 0.8]}
  - {id: range_cooker, room: kitchen_diner, rect: [5.3, 7.9, 5.95, 8.9], height: 0.9, color: [0.6, 0.1, 0.1]}
  # utility room
  - {id: washing_machine, room: utility_room, rect: [0.05, 11.9, 0.65, 12.45], height: 0.85, color: [0.95, 0.95, 0.95]}
  - {id: tumble_dryer, room: utility_room, rect: [0.7, 11.9, 1.3, 12.45], height: 0.85, color: [0.95, 0.95, 0.95]}
  - {id: shelf, room: utility_room, rect: [2.55, 10.95, 2.95, 12.45], height: 0.6}
  # hallway
  - {id: boot_bench, room: hallway, rect: [6.1, 9.5, 7.5, 9.95], height: 0.45, color: [0.45, 0.3, 0.2]}
  # bathroom
  - {id: bathtub, room: bathroom, rect: [10.25, 0.05, 10.95, 1.75], height: 0.55}
  - {id: toilet, room: bathroom, rect: [10.4, 2.35, 10.95, 2.95], height: 0.42}
  - {id: washbasin, room: bathroom, rect: [9.0, 2.5, 9.7, 2.95], height: 0.85}
  # main bedroom
  - {id: bed, room: bedroom, rect: [9.95, 4.2, 11.95, 5.8], height: 0.5, color: [0.9, 0.9, 0.95]}
  - {id: nightstand, room: bedroom, rect: [11.45, 5.85, 11.95, 6.35], height: 0.55}
  - {id: bedside_cabinet, room: bedroom, rect: [11.45, 3.65, 11.95, 4.15], height: 0.55}
  - {id: wardrobe, room: bedroom, rect: [8.95, 6.4, 10.2, 6.95], height: 2.0}
  - {id: dressing_table, room: bedroom, rect: [8.95, 3.05, 10.0, 3.5], height: 0.75}
  # son's room
  - {id: single_bed, room: small_bedroom, rect: [9.95, 9.0, 11.95, 9.95], height: 0.45, color: [0.3, 0.5, 0.7]}
  - {id: desk, room: small_bedroom, rect: [11.35, 7.05, 11.95, 8.25], height: 0.75}

places:
  - {id: wastebasket, kind: wastebasket, room: kitchen_diner, position: [4.8, 9.1], size: [0.4, 0.4, 0.4]}
  - {id: plant, kind: plant, room: living_room, position: [5.6, 0.3], size: [0.3, 0.3, 0.6]}
  - {id: dog_bed, kind: dog_bed, room: kitchen_diner, position: [4.2, 5.0], size: [0.8, 0.6, 0.15]}

objects:
  - {id: remote, kind: remote, state: box, shape: box, on: coffee_table, position: [2.5, 1.8], size: [0.02, 0.07, 0.0125]}
  - {id: newspaper, kind: newspaper, state: box, shape: box, on: armchair, position: [0.5, 1.8], size: [0.15, 0.2, 0.01], mass: 0.2}
  - {id: teacup, kind: tea, state: cup, shape: cylinder, on: dining_table, position: [2.0, 6.9], size: [0.04, 0.045], hot: true}
  - {id: apple, kind: apple, shape: sphere, on: dining_table, position: [3.1, 7.1], size: [0.04], mass: 0.2, color: [0.2, 0.7, 0.2]}
  - {id: watering_can, kind: watering_can, shape: cylinder, on: worktop, position: [3.4, 9.7], size: [0.07, 0.1], mass: 1.2, water: 0.5}
  - {id: detergent, kind: detergent, state: bottle, shape: cylinder, on: shelf, position: [2.75, 11.3], size: [0.05, 0.12], mass: 1.0}
  - {id: laundry_basket, kind: basket, state: box, shape: box, position: [1.6, 11.9], size: [0.25, 0.2, 0.15], mass: 2.0}
  - {id: keys, kind: keys, state: box, shape: box, on: boot_bench, position: [7.2, 9.7], size: [0.03, 0.04, 0.01], mass: 0.1}
  - {id: book, kind: book, state: box, shape: box, on: nightstand, position: [11.75, 6.15], size: [0.03, 0.08, 0.1]}
  - {id: glasses, kind: glasses, state: case, shape: box, on: dressing_table, position: [9.5, 3.3], size: [0.08, 0.03, 0.02], mass: 0.1}

people:
  mother: {room: kitchen_diner, position: [4.2, 7.0], yaw: 180}
  grandmother: {room: living_room, position: [1.3, 2.9], yaw: 0}
  son: {room: small_bedroom, position: [10.5, 8.0], yaw: 0}
  father: {room: utility_room, position: [1.8, 11.2], yaw: 90}

robot: {position: [7.0, 3.8], yaw: 90}

synonyms: {aga: range_cooker, boot room: utility_room, sitting room: living_room, welsh dresser: dresser, stove: wood_stove}
