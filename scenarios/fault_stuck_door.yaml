# The bedroom door sticks: opening it fails more often than the route allows.
name: fault_stuck_door
description: "A stuck door cannot be opened; the robot stops safely and says why"
user: father
context: {location: bedroom, time: "09:00", noise: calm}
world: closed_door
faults:
  - {kind: stuck_door, door: bedroom}
turns:
  - say: Open the bedroom door
  - answer: "no, leave it"   # to "...door stuck; try again?"
expect: {outcome: failed}
