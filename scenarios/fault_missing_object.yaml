# The coke is not in the house: finding it fails and the robot says so.
name: fault_missing_object
description: "No coke anywhere: the robot cannot find it and ends the task safely"
user: father
context: {location: bedroom, time: "20:00", noise: calm}
world: default
faults:
  - {kind: missing_object, object: coke_can}
turns:
  - say: Bring me a coke
  - answer: A can of coke is also O.K.
expect: {outcome: failed}
