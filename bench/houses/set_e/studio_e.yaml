# Studio E: a 6.4 m x 5.2 m one-room studio (bed, sofa corner, desk, and a kitchen corner in the
# south-east) with a small separate bathroom off its east wall.
description: a one-room studio with a kitchen corner and a small bathroom
rooms:
  studio:   {rect: [0.0, 0.0, 6.4, 5.2], floor: [0.78, 0.68, 0.52]}
  bathroom: {rect: [6.4, 2.8, 8.4, 5.2], floor: [0.85, 0.90, 0.95]}

doors:
  - {id: bathroom, between: [bathroom, studio], at: [6.4, 4.0], width: 0.75}

furniture:
  # kitchen corner
  - {id: counter, room: studio, rect: [5.8, 0.0, 6.4, 2.4], height: 0.9, color: [0.92, 0.92, 0.90]}
  - {id: stove, room: studio, rect: [5.1, 0.0, 5.8, 0.6], height: 0.9, color: [0.25, 0.25, 0.25]}
  - {id: fridge, room: studio, rect: [4.4, 0.0, 5.1, 0.65], height: 1.75, color: [0.95, 0.95, 0.95]}
  - {id: dining_table, room: studio, rect: [4.2, 1.5, 5.0, 2.3], height: 0.75, color: [0.70, 0.55, 0.35]}
  # sitting corner
  - {id: sofa, room: studio, rect: [2.6, 0.8, 3.4, 2.6], height: 0.45, color: [0.55, 0.35, 0.30]}
  - {id: coffee_table, room: studio, rect: [1.3, 1.2, 2.0, 2.2], height: 0.4, color: [0.55, 0.40, 0.25]}
  - {id: tv_stand, room: studio, rect: [0.0, 1.0, 0.45, 2.4], height: 0.5, color: [0.15, 0.15, 0.15]}
  # sleeping and working corner
  - {id: wardrobe, room: studio, rect: [0.0, 2.5, 0.6, 3.15], height: 2.0, color: [0.60, 0.50, 0.40]}
  - {id: bed, room: studio, rect: [0.0, 3.2, 1.6, 5.2], height: 0.5, color: [0.90, 0.90, 0.95]}
  - {id: nightstand, room: studio, rect: [1.65, 4.75, 2.1, 5.2], height: 0.55, color: [0.50, 0.35, 0.20]}
  - {id: desk, room: studio, rect: [2.9, 4.6, 4.2, 5.2], height: 0.75, color: [0.85, 0.80, 0.70]}
  - {id: bookshelf, room: studio, rect: [4.3, 4.85, 5.4, 5.2], height: 1.8, color: [0.60, 0.45, 0.30]}
  # bathroom
  - {id: shower, room: bathroom, rect: [7.5, 4.3, 8.4, 5.2], height: 2.0, color: [0.80, 0.90, 0.95]}
  - {id: toilet, room: bathroom, rect: [7.95, 3.4, 8.4, 4.0], height: 0.4, color: [0.97, 0.97, 0.97]}
  - {id: washbasin, room: bathroom, rect: [7.2, 2.8, 7.9, 3.25], height: 0.85, color: [0.97, 0.97, 0.97]}

places:
  - {id: wastebasket, kind: wastebasket, room: studio, position: [3.95, 0.25], size: [0.35, 0.35, 0.45]}
  - {id: plant, kind: plant, room: studio, position: [0.3, 0.3], size: [0.35, 0.35, 0.9]}

objects:
  - {id: coke_can, kind: coke, state: can, shape: cylinder, on: counter, position: [6.1, 1.2], size: [0.033, 0.06], mass: 0.35, color: [0.80, 0.05, 0.05]}
  - {id: cereal_box, kind: cereal, state: box, shape: box, on: counter, position: [6.1, 0.4], size: [0.03, 0.1, 0.14], mass: 0.4, color: [0.90, 0.70, 0.10]}
  - {id: frying_pan, kind: frying_pan, state: pan, shape: cylinder, on: stove, position: [5.45, 0.3], size: [0.13, 0.03], mass: 1.0, color: [0.20, 0.20, 0.20]}
  - {id: cup, kind: cup, state: cup, shape: cylinder, on: dining_table, position: [4.45, 1.9], size: [0.04, 0.05], color: [0.95, 0.95, 0.85]}
  - {id: kitchen_chair, kind: chair, state: box, shape: box, position: [4.6, 2.6], size: [0.22, 0.22, 0.45], mass: 5.0, color: [0.65, 0.50, 0.30]}
  - {id: book, kind: book, state: box, shape: box, on: coffee_table, position: [1.6, 1.5], size: [0.08, 0.11, 0.015], color: [0.60, 0.20, 0.50]}
  - {id: remote, kind: remote, state: box, shape: box, on: coffee_table, position: [1.7, 1.95], size: [0.02, 0.07, 0.0125]}
  - {id: water_bottle, kind: water, state: bottle, shape: cylinder, on: nightstand, position: [1.8, 5.05], size: [0.035, 0.12], mass: 0.55, color: [0.60, 0.80, 0.95]}
  - {id: phone, kind: phone, state: box, shape: box, on: nightstand, position: [1.9, 4.85], size: [0.035, 0.075, 0.005], mass: 0.2}
  - {id: laptop, kind: laptop, state: box, shape: box, on: desk, position: [3.5, 4.9], size: [0.15, 0.11, 0.01], mass: 1.5, color: [0.30, 0.30, 0.32]}
  - {id: desk_chair, kind: chair, state: box, shape: box, position: [3.55, 4.2], size: [0.22, 0.22, 0.45], mass: 6.0, color: [0.20, 0.20, 0.25]}
  - {id: toothbrush, kind: toothbrush, state: box, shape: box, on: washbasin, position: [7.7, 3.05], size: [0.01, 0.09, 0.01], mass: 0.02}

people:
  daughter: {room: studio, position: [5.4, 1.3], yaw: 0}
  guest: {room: studio, position: [2.3, 2.85], yaw: -90}

robot: {position: [3.8, 3.3], yaw: 0}

synonyms: {kitchenette: counter, hob: stove, pan: frying_pan}
