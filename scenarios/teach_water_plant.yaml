# No case waters plants: the user teaches the task by text demonstration.
name: teach_water_plant
description: "Teach the robot to water the plant, step by step"
user: father
context: {location: bedroom, time: "10:00", noise: calm}
world: default
turns:
  - say: "teach: water the plant"
  - teach:
      - find the watering can
      - grasp it
      - go to the plant
      - pour water
      - put the can back
  - answer: "yes"
expect: {outcome: success, asks: 2, retained: true}  # asks: the demonstration, the confirmation
