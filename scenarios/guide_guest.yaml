# Guiding: take the guest from the living room to the kitchen.
name: guide_guest
description: "Guide the guest to the kitchen"
user: guest
context: {location: living_room, time: "18:30", noise: normal}
world: {base: default, people: {guest: {room: living_room, position: [3.5, 1.6], yaw: 0}}}
turns:
  - say: Guide me to the kitchen
  - answer: "yes"   # "please follow me to the kitchen ... ready?"
expect: {outcome: success}
