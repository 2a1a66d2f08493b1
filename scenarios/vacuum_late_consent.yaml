# The user model learns a standing consent: a yes to vacuuming the living room late is
# remembered, so the second night the robot says so instead of asking again.
name: vacuum_late_consent
description: "Vacuum the living room at 23:40 twice: asked once, the yes remembered for the father"
user: father
context: {location: living_room, time: "23:40", noise: calm}
world:
  base: default
  people: {father: {room: living_room, position: [3.5, 1.6], yaw: 0}}
turns:
  - say: Vacuum the living room
  - answer: "yes"
  - say: Hoover the lounge
expect: {outcome: success, asks: 1}
