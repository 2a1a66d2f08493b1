# Someone took the coke to the bedroom: not where the world model has it, the robot searches
# the nearest rooms not searched yet (rules/repair.clp) and finds it there.
name: fault_moved_object
description: "The coke was moved to the bedroom: the robot searches room by room and finds it"
user: son
context: {location: bedroom, time: "01:00", noise: calm}
world: {base: default, people: {son: {room: bedroom, position: [2.9, 6.5], yaw: -90}}}
faults:
  - {kind: moved_object, object: coke_can, to: bedroom}
turns:
  - say: Bring me a coke
  - answer: "yes"   # "I found a can of coke, not a glass. Is a can of coke O.K.?"
expect: {outcome: success, asks: 1}
