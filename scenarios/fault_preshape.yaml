# Fig. 7 step 14: pre-shaping the gripper fails once; back to the arm motion planner (13).
name: fault_preshape
description: "Pre-shaping the gripper fails once; the arm motion is re-planned"
user: son
context: {location: bedroom, time: "01:00", noise: calm}
world: {base: default, people: {son: {room: bedroom, position: [2.9, 6.5], yaw: -90}}}
faults:
  - {action: PreshapeGripper, times: 1}
turns:
  - say: Bring me a coke
  - answer: A can of coke is also O.K.
expect: {outcome: success, asks: 1}
