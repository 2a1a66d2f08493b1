# A large open-plan loft, 18 m by 11 m, in a converted warehouse.
# Along the south windows the kitchen, the dining area and the living area run into each
# other: each pair of them shares a wall that is mostly open, with two 2.5 m openings
# (doorways that are always left open) and only a short pier between them.
# Along the north side: the entrance, the bathroom and the bedroom off the entrance,
# and a guest room off the living area. The bathroom door is closed.
#
#  y
# 11 +----------+-----------+--------------+--------------+
#    | bathroom | entrance  |   bedroom    |  guest_room  |
#    |  (closed)D robot     D   bed        |   sofa_bed   |
#  7 +----------+------D----+--------------+---D----------+
#    | kitchen            ::    dining_area   ::   living_area   |
#    | counter  island    ::  ==long table==  ::   sofa  tv      |
#    |                    ::                  ::                 |
#  0 +--------------------+-------------------+------------------+  x
#    0                   5.5                  11                 18
#    (:: = two 2.5 m openings per shared wall)
description: a large open-plan loft where the kitchen, the dining area with a long table and the living area run into each other, with a bedroom, a bathroom and a guest room behind doors
rooms:
  kitchen:     {rect: [0.0, 0.0, 5.5, 7.0], floor: [0.62, 0.62, 0.62]}
  dining_area: {rect: [5.5, 0.0, 11.0, 7.0], floor: [0.70, 0.55, 0.40]}
  living_area: {rect: [11.0, 0.0, 18.0, 7.0], floor: [0.70, 0.55, 0.40]}
  bathroom:    {rect: [0.0, 7.0, 3.5, 11.0], floor: [0.85, 0.90, 0.95]}
  entrance:    {rect: [3.5, 7.0, 7.0, 11.0], floor: [0.55, 0.55, 0.58]}
  bedroom:     {rect: [7.0, 7.0, 12.5, 11.0], floor: [0.78, 0.70, 0.86]}
  guest_room:  {rect: [12.5, 7.0, 18.0, 11.0], floor: [0.80, 0.76, 0.66]}

doors:
  # the open-plan openings, left open
  - {id: kitchen_south_opening, between: [kitchen, dining_area], at: [5.5, 1.35], width: 2.5}
  - {id: kitchen_north_opening, between: [kitchen, dining_area], at: [5.5, 5.65], width: 2.5}
  - {id: living_south_opening, between: [dining_area, living_area], at: [11.0, 1.35], width: 2.5}
  - {id: living_north_opening, between: [dining_area, living_area], at: [11.0, 5.65], width: 2.5}
  # real doors
  - {id: entrance, between: [entrance, dining_area], at: [6.3, 7.0], width: 1.2}
  - {id: bathroom, between: [entrance, bathroom], at: [3.5, 9.0], width: 0.9, open: false}
  - {id: bedroom, between: [entrance, bedroom], at: [7.0, 9.5], width: 0.9}
  - {id: guest_room, between: [living_area, guest_room], at: [13.5, 7.0], width: 0.9}

furniture:
  # kitchen
  - {id: kitchen_counter, room: kitchen, rect: [0.0, 0.0, 0.65, 6.3], height: 0.9}
  - {id: fridge, room: kitchen, rect: [0.0, 6.3, 0.75, 7.0], height: 1.9, color: [0.85, 0.85, 0.88]}
  - {id: kitchen_island, room: kitchen, rect: [1.6, 2.5, 2.9, 4.8], height: 0.9, color: [0.30, 0.30, 0.32]}
  - {id: pantry_shelf, room: kitchen, rect: [1.2, 6.6, 2.8, 7.0], height: 2.0, color: [0.50, 0.38, 0.25]}
  # dining area
  - {id: dining_table, room: dining_area, rect: [6.2, 2.65, 10.2, 3.85], height: 0.75, color: [0.45, 0.30, 0.18]}
  - {id: sideboard, room: dining_area, rect: [7.9, 6.5, 9.4, 7.0], height: 0.9, color: [0.35, 0.25, 0.15]}
  # living area
  - {id: sofa, room: living_area, rect: [14.0, 2.0, 14.9, 4.8], height: 0.45, color: [0.25, 0.35, 0.45]}
  - {id: coffee_table, room: living_area, rect: [15.5, 2.6, 16.5, 3.8], height: 0.4}
  - {id: tv_stand, room: living_area, rect: [17.5, 2.0, 18.0, 4.5], height: 0.5, color: [0.15, 0.15, 0.15]}
  - {id: armchair, room: living_area, rect: [15.8, 0.2, 16.8, 1.1], height: 0.45, color: [0.60, 0.35, 0.20]}
  - {id: bookshelf, room: living_area, rect: [13.8, 0.0, 15.4, 0.4], height: 2.0, color: [0.45, 0.32, 0.20]}
  # entrance
  - {id: console_table, room: entrance, rect: [3.5, 7.0, 3.9, 7.9], height: 0.8}
  - {id: shoe_bench, room: entrance, rect: [4.0, 10.6, 5.5, 11.0], height: 0.45}
  # bathroom
  - {id: bathtub, room: bathroom, rect: [0.0, 9.3, 0.8, 11.0], height: 0.55}
  - {id: washbasin, room: bathroom, rect: [1.3, 10.5, 2.3, 11.0], height: 0.85}
  - {id: toilet, room: bathroom, rect: [0.0, 7.2, 0.6, 7.9], height: 0.4}
  - {id: washing_machine, room: bathroom, rect: [2.7, 7.0, 3.5, 7.65], height: 0.85}
  - {id: bathroom_shelf, room: bathroom, rect: [2.8, 10.7, 3.5, 11.0], height: 1.6}
  # bedroom
  - {id: bed, room: bedroom, rect: [9.2, 9.0, 11.0, 11.0], height: 0.55, color: [0.85, 0.85, 0.80]}
  - {id: bedside_table, room: bedroom, rect: [8.6, 10.5, 9.15, 11.0], height: 0.55}
  - {id: nightstand, room: bedroom, rect: [11.05, 10.5, 11.6, 11.0], height: 0.55}
  - {id: wardrobe, room: bedroom, rect: [11.9, 7.0, 12.5, 9.0], height: 2.1}
  - {id: dresser, room: bedroom, rect: [7.6, 7.0, 9.2, 7.5], height: 0.85}
  # guest room
  - {id: sofa_bed, room: guest_room, rect: [15.5, 9.9, 18.0, 11.0], height: 0.45, color: [0.50, 0.55, 0.45]}
  - {id: desk, room: guest_room, rect: [17.4, 7.3, 18.0, 8.8], height: 0.75}
  - {id: bookcase, room: guest_room, rect: [12.5, 9.5, 12.9, 11.0], height: 2.0}

places:
  - {id: wastebasket, kind: wastebasket, room: kitchen, position: [1.0, 0.3], size: [0.4, 0.4, 0.4]}
  - {id: plant, kind: plant, room: living_area, position: [17.6, 6.6], size: [0.4, 0.4, 0.8]}
  - {id: dining_plant, kind: plant, room: dining_area, position: [10.6, 3.3], size: [0.3, 0.3, 0.5]}
  - {id: coat_stand, kind: coat_stand, room: entrance, position: [6.6, 10.6], size: [0.4, 0.4, 1.8]}

objects:
  # kitchen
  - {id: coffee_maker, kind: coffee_maker, state: box, shape: box, on: kitchen_counter, position: [0.32, 5.6], size: [0.12, 0.1, 0.15], mass: 3.0}
  - {id: olive_oil, kind: olive_oil, state: bottle, shape: cylinder, on: kitchen_counter, position: [0.32, 4.0], size: [0.035, 0.13], mass: 0.8}
  - {id: coke_can, kind: coke, state: can, shape: cylinder, on: kitchen_counter, position: [0.32, 1.5], size: [0.033, 0.06], mass: 0.35}
  - {id: apple, kind: apple, shape: sphere, on: kitchen_island, position: [2.0, 3.0], size: [0.04], mass: 0.2}
  - {id: banana, kind: banana, state: box, shape: box, on: kitchen_island, position: [2.5, 3.1], size: [0.09, 0.02, 0.02], mass: 0.15}
  - {id: cutting_board, kind: cutting_board, state: box, shape: box, on: kitchen_island, position: [2.25, 4.2], size: [0.2, 0.15, 0.01], mass: 0.8}
  - {id: kitchen_cup, kind: cup, state: cup, shape: cylinder, on: pantry_shelf, position: [1.6, 6.8], size: [0.04, 0.05]}
  - {id: cereal_box, kind: cereal, state: box, shape: box, on: pantry_shelf, position: [2.3, 6.8], size: [0.1, 0.035, 0.15], mass: 0.5}
  - {id: juice, kind: juice, state: carton, shape: box, on: fridge, size: [0.05, 0.05, 0.12], mass: 1.0}
  # dining area: spread along the long table
  - {id: water_jug, kind: water, state: jug, shape: cylinder, on: dining_table, position: [6.6, 3.25], size: [0.07, 0.12], mass: 1.5}
  - {id: wine_glass, kind: wine_glass, state: glass, shape: cylinder, on: dining_table, position: [7.4, 3.0], size: [0.04, 0.09], mass: 0.2}
  - {id: plate, kind: plate, shape: cylinder, on: dining_table, position: [8.2, 3.3], size: [0.12, 0.01], mass: 0.5}
  - {id: salt_shaker, kind: salt, state: shaker, shape: cylinder, on: dining_table, position: [8.9, 3.5], size: [0.02, 0.04], mass: 0.1}
  - {id: candle, kind: candle, shape: cylinder, on: dining_table, position: [9.3, 3.25], size: [0.03, 0.1], mass: 0.3}
  - {id: dining_cup, kind: cup, state: cup, shape: cylinder, on: dining_table, position: [9.9, 3.0], size: [0.04, 0.05], hot: true}
  - {id: wine_bottle, kind: wine, state: bottle, shape: cylinder, on: sideboard, position: [8.2, 6.75], size: [0.04, 0.15], mass: 1.3}
  - {id: napkins, kind: napkins, state: box, shape: box, on: sideboard, position: [9.0, 6.75], size: [0.1, 0.1, 0.02], mass: 0.1}
  # living area
  - {id: remote, kind: remote, state: box, shape: box, on: coffee_table, position: [15.8, 3.0], size: [0.02, 0.07, 0.0125]}
  - {id: game_controller, kind: game_controller, state: box, shape: box, on: coffee_table, position: [16.2, 3.5], size: [0.075, 0.05, 0.03], mass: 0.25}
  - {id: magazine, kind: magazine, state: box, shape: box, on: sofa, position: [14.45, 4.3], size: [0.1, 0.14, 0.005], mass: 0.2}
  - {id: book, kind: book, state: box, shape: box, on: bookshelf, position: [14.6, 0.2], size: [0.08, 0.03, 0.1]}
  - {id: speaker, kind: speaker, state: box, shape: box, on: tv_stand, position: [17.75, 4.2], size: [0.06, 0.06, 0.1], mass: 1.0}
  - {id: cushion, kind: cushion, state: box, shape: box, position: [13.3, 3.2, 0.08], size: [0.2, 0.2, 0.08], mass: 0.4}
  # entrance
  - {id: keys, kind: keys, state: box, shape: box, on: console_table, position: [3.7, 7.4], size: [0.04, 0.03, 0.01], mass: 0.1}
  - {id: umbrella, kind: umbrella, shape: cylinder, position: [5.9, 10.7, 0.45], size: [0.03, 0.45], mass: 0.5}
  # bathroom
  - {id: shampoo, kind: shampoo, state: bottle, shape: cylinder, on: bathtub, position: [0.4, 10.7], size: [0.03, 0.1], mass: 0.4}
  - {id: toothpaste, kind: toothpaste, state: box, shape: box, on: washbasin, position: [1.6, 10.75], size: [0.09, 0.02, 0.02], mass: 0.1}
  - {id: towel, kind: towel, state: box, shape: box, on: bathroom_shelf, position: [3.15, 10.85], size: [0.15, 0.1, 0.05], mass: 0.4}
  - {id: laundry_basket, kind: basket, state: box, shape: box, position: [1.6, 7.5, 0.15], size: [0.25, 0.2, 0.15], mass: 2.0}
  # bedroom
  - {id: watch, kind: watch, state: box, shape: box, on: bedside_table, size: [0.025, 0.02, 0.01], mass: 0.05}
  - {id: novel, kind: book, state: box, shape: box, on: nightstand, size: [0.07, 0.1, 0.015], mass: 0.3}
  - {id: perfume, kind: perfume, state: bottle, shape: cylinder, on: dresser, position: [8.0, 7.25], size: [0.03, 0.06], mass: 0.2}
  - {id: phone, kind: phone, state: box, shape: box, on: dresser, position: [8.8, 7.25], size: [0.04, 0.075, 0.005], mass: 0.2}
  # guest room
  - {id: laptop, kind: laptop, state: box, shape: box, on: desk, position: [17.7, 8.0], size: [0.12, 0.17, 0.01], mass: 1.5}
  - {id: suitcase, kind: suitcase, state: box, shape: box, position: [14.5, 10.5, 0.3], size: [0.35, 0.2, 0.3], mass: 12.0}

people:
  father: {room: kitchen, position: [2.0, 5.5], yaw: -90}
  daughter: {room: dining_area, position: [8.2, 5.0], yaw: -90}
  mother: {room: living_area, position: [15.0, 5.5], yaw: 0}
  guest: {room: guest_room, position: [14.5, 9.0], yaw: 90}

robot: {position: [5.2, 9.2], yaw: -90}

blocked:   # a stack of moving boxes by the living-area window
  - [16.8, 5.8, 17.5, 6.5]

synonyms: {hallway: entrance, island: kitchen_island, spare room: guest_room, big table: dining_table, telly stand: tv_stand}
