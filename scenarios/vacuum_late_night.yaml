# The interaction model: vacuuming at 01:00 would wake the house, so the robot asks first.
name: vacuum_late_night
description: "Vacuum at 01:00: the robot asks whether to go ahead; the user says no"
user: father
context: {location: bedroom, time: "01:00", noise: calm}
world: default
turns:
  - say: Vacuum the living room
  - answer: "no"
expect: {outcome: refused, asks: 1, retained: false}
