# Fig. 7 step 10: near-field identification fails once; the recovery route goes back.
name: fault_near_field
description: "Near-field identification of the coke fails once and is recovered"
user: son
context: {location: bedroom, time: "01:00", noise: calm}
world: {base: default, people: {son: {room: bedroom, position: [2.9, 6.5], yaw: -90}}}
faults:
  - {action: FindLocationFromVision, value: near-field, times: 1}
turns:
  - say: Bring me a coke
  - answer: A can of coke is also O.K.
expect: {outcome: success, asks: 1}
