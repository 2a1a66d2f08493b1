# A small old cottage, 7.6 m by 7 m, with low rooms and narrow old doorways.
# The front door opens into the parlour; the kitchen is through a door in the parlour's
# east wall; a tiny back passage behind the parlour leads to the bathroom, the main
# bedroom and the little box room. No loop: every room has one way in.
# Furniture stands against the walls to leave the small floors free. The doorways are
# narrow: 0.8 m from the parlour, 0.75 m for the old inner doors off the passage.
#
#  y
#  7 +-----------+---------+
#    | bedroom   | box_room|
#    | bed  [ns] | bed desk|
#  4.6           +---D-----+---------+ 5.4
#    |           D passage D bathroom|
#  3.4 +---------+--D--+-------------+
#    | parlour         | kitchen     |
#    |  mantelpiece    D  dresser    |
#    | settee  sill    |  range      |
#  0 +-----------------+-------------+  x
#    0         3   4.0 5.4           7.6
description: a small old cottage with narrow doorways, a parlour with a mantelpiece, a box room and a book on the windowsill
rooms:
  parlour:   {rect: [0.0, 0.0, 4.0, 3.4], floor: [0.72, 0.60, 0.45]}
  kitchen:   {rect: [4.0, 0.0, 7.6, 3.4], floor: [0.80, 0.75, 0.62]}
  passage:   {rect: [3.0, 3.4, 5.4, 4.6], floor: [0.60, 0.50, 0.40]}
  bathroom:  {rect: [5.4, 3.4, 7.6, 5.4], floor: [0.85, 0.90, 0.95]}
  bedroom:   {rect: [0.0, 3.4, 3.0, 7.0], floor: [0.78, 0.70, 0.80]}
  box_room:  {rect: [3.0, 4.6, 5.4, 7.0], floor: [0.70, 0.78, 0.70]}

doors:
  - {id: kitchen, between: [parlour, kitchen], at: [4.0, 1.0], width: 0.8}
  - {id: passage, between: [parlour, passage], at: [3.5, 3.4], width: 0.8}
  - {id: bathroom, between: [passage, bathroom], at: [5.4, 4.0], width: 0.75, open: false}
  - {id: bedroom, between: [passage, bedroom], at: [3.0, 4.0], width: 0.75}
  - {id: box_room, between: [passage, box_room], at: [4.9, 4.6], width: 0.75}

furniture:
  # parlour: everything against the walls
  - {id: settee, room: parlour, rect: [0.0, 0.0, 1.9, 0.8], height: 0.45, color: [0.45, 0.25, 0.25]}
  - {id: side_table, room: parlour, rect: [0.0, 0.85, 0.5, 1.35], height: 0.55, color: [0.45, 0.30, 0.18]}
  - {id: armchair, room: parlour, rect: [0.0, 1.5, 0.8, 2.3], height: 0.45, color: [0.30, 0.40, 0.30]}
  - {id: windowsill, room: parlour, rect: [2.0, 0.0, 3.0, 0.25], height: 0.9, color: [0.95, 0.95, 0.92]}
  - {id: mantelpiece, room: parlour, rect: [1.0, 3.1, 2.2, 3.4], height: 1.2, color: [0.55, 0.50, 0.45]}
  - {id: footstool, room: parlour, rect: [1.0, 1.6, 1.4, 2.0], height: 0.35}
  # kitchen
  - {id: range_cooker, room: kitchen, rect: [5.0, 0.0, 6.0, 0.6], height: 0.9, color: [0.55, 0.10, 0.10]}
  - {id: kitchen_counter, room: kitchen, rect: [6.0, 0.0, 7.6, 0.6], height: 0.9}
  - {id: dresser, room: kitchen, rect: [7.2, 1.0, 7.6, 2.6], height: 1.9, color: [0.45, 0.32, 0.20]}
  - {id: kitchen_table, room: kitchen, rect: [4.9, 1.8, 6.1, 2.6], height: 0.75, color: [0.60, 0.45, 0.30]}
  # bathroom
  - {id: bathtub, room: bathroom, rect: [6.2, 4.7, 7.6, 5.4], height: 0.55}
  - {id: washbasin, room: bathroom, rect: [6.8, 3.4, 7.6, 3.85], height: 0.85}
  - {id: toilet, room: bathroom, rect: [7.1, 4.0, 7.6, 4.6], height: 0.4}
  # bedroom
  - {id: bed, room: bedroom, rect: [0.0, 4.8, 1.4, 7.0], height: 0.5, color: [0.80, 0.75, 0.65]}
  - {id: nightstand, room: bedroom, rect: [1.45, 6.5, 1.9, 7.0], height: 0.55}
  - {id: wardrobe, room: bedroom, rect: [0.0, 3.4, 1.2, 4.0], height: 1.9, color: [0.40, 0.28, 0.18]}
  - {id: bedroom_windowsill, room: bedroom, rect: [2.0, 6.75, 3.0, 7.0], height: 0.9, color: [0.95, 0.95, 0.92]}
  - {id: chest_of_drawers, room: bedroom, rect: [2.5, 5.3, 3.0, 6.3], height: 0.8}
  # box room
  - {id: single_bed, room: box_room, rect: [3.0, 5.1, 3.9, 7.0], height: 0.45, color: [0.40, 0.55, 0.70]}
  - {id: desk, room: box_room, rect: [4.6, 6.45, 5.4, 7.0], height: 0.72}
  - {id: shelf, room: box_room, rect: [5.0, 5.5, 5.4, 6.3], height: 1.5}

places:
  - {id: wastebasket, kind: wastebasket, room: kitchen, position: [7.3, 3.1], size: [0.35, 0.35, 0.35]}
  - {id: plant, kind: plant, room: parlour, position: [0.35, 3.05], size: [0.3, 0.3, 0.4]}
  - {id: dog_basket, kind: dog_basket, room: kitchen, position: [4.6, 3.0], size: [0.6, 0.45, 0.2]}

objects:
  - {id: remote, kind: remote, state: box, shape: box, on: side_table, position: [0.25, 1.0], size: [0.02, 0.07, 0.0125]}
  - {id: reading_glasses, kind: glasses, state: box, shape: box, on: side_table, position: [0.25, 1.22], size: [0.07, 0.03, 0.02], mass: 0.05}
  - {id: candle, kind: candle, shape: cylinder, on: mantelpiece, position: [1.3, 3.25], size: [0.03, 0.08], mass: 0.2}
  - {id: clock, kind: clock, state: box, shape: box, on: mantelpiece, position: [1.9, 3.25], size: [0.08, 0.05, 0.1], mass: 0.6}
  - {id: paperback, kind: book, state: box, shape: box, on: windowsill, position: [2.5, 0.12], size: [0.065, 0.1, 0.012], mass: 0.25}
  - {id: teapot, kind: teapot, shape: cylinder, on: kitchen_table, position: [5.3, 2.2], size: [0.08, 0.07], hot: true, mass: 1.0}
  - {id: cup, kind: cup, state: cup, shape: cylinder, on: kitchen_table, position: [5.8, 2.3], size: [0.04, 0.05], hot: true}
  - {id: jam_jar, kind: jam, state: jar, shape: cylinder, on: dresser, position: [7.4, 1.4], size: [0.04, 0.05], mass: 0.4}
  - {id: plate, kind: plate, shape: cylinder, on: dresser, position: [7.4, 2.2], size: [0.1, 0.01], mass: 0.4}
  - {id: kettle, kind: kettle, shape: cylinder, on: range_cooker, position: [5.5, 0.3], size: [0.09, 0.1], mass: 1.2}
  - {id: milk, kind: milk, state: bottle, shape: cylinder, on: kitchen_counter, position: [7.0, 0.3], size: [0.04, 0.1], mass: 0.6}
  - {id: soap, kind: soap, state: box, shape: box, on: washbasin, position: [7.2, 3.62], size: [0.04, 0.025, 0.015], mass: 0.1}
  - {id: towel, kind: towel, state: box, shape: box, on: bathtub, position: [6.6, 5.05], size: [0.15, 0.1, 0.03], mass: 0.4}
  - {id: book, kind: book, state: box, shape: box, on: nightstand, size: [0.08, 0.11, 0.015]}
  - {id: alarm_clock, kind: alarm_clock, state: box, shape: box, on: bedroom_windowsill, position: [2.4, 6.87], size: [0.05, 0.04, 0.05], mass: 0.3}
  - {id: vase, kind: vase, shape: cylinder, on: bedroom_windowsill, position: [2.8, 6.87], size: [0.05, 0.1], mass: 0.5}
  - {id: hatbox, kind: hatbox, shape: cylinder, on: wardrobe, size: [0.15, 0.1], mass: 0.5}
  - {id: hairbrush, kind: hairbrush, state: box, shape: box, on: chest_of_drawers, position: [2.75, 5.6], size: [0.03, 0.1, 0.02], mass: 0.15}
  - {id: school_book, kind: book, state: box, shape: box, on: desk, position: [4.9, 6.7], size: [0.1, 0.14, 0.01], mass: 0.4}
  - {id: phone, kind: phone, state: box, shape: box, on: desk, position: [5.25, 6.75], size: [0.04, 0.075, 0.005], mass: 0.2}
  - {id: model_ship, kind: model_ship, state: box, shape: box, on: shelf, position: [5.2, 5.9], size: [0.06, 0.15, 0.08], mass: 0.3}

people:
  grandmother: {room: parlour, position: [1.3, 1.2], yaw: 90}
  mother: {room: kitchen, position: [6.6, 1.1], yaw: -90}
  son: {room: box_room, position: [4.3, 5.8], yaw: 90}

robot: {position: [2.6, 1.8], yaw: 90}

synonyms: {front room: parlour, cooker: range_cooker, aga: range_cooker, welsh dresser: dresser, little bedroom: box_room, settle: settee}
