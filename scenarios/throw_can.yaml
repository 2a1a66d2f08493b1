# Throwing: the coke can goes into the wastebasket.
name: throw_can
description: "Throw the coke can into the wastebasket"
user: father
context: {location: bedroom, time: "21:00", noise: calm}
world: default
turns:
  - say: Throw the coke can into the wastebasket
expect: {outcome: success}
