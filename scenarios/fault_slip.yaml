# The can slips from the gripper once; the task model plans the arm again and regrasps.
name: fault_slip
description: "The grasped can slips once and is grasped again from a re-planned approach"
user: son
context: {location: bedroom, time: "01:00", noise: calm}
world: {base: default, people: {son: {room: bedroom, position: [2.9, 6.5], yaw: -90}}}
faults:
  - {kind: slip, times: 1}
turns:
  - say: Bring me a coke
  - answer: A can of coke is also O.K.
expect: {outcome: success, asks: 1}
