# Fig. 7 step 17: the way back to the user is blocked once; re-plan the path (16).
name: fault_navigation_to_user
description: "Navigation to the user is blocked once; the path is re-planned"
user: son
context: {location: bedroom, time: "01:00", noise: calm}
world: {base: default, people: {son: bedroom}}
faults:
  - {kind: blocked_path, target: user, times: 1}
turns:
  - say: Bring me a coke
  - answer: A can of coke is also O.K.
expect: {outcome: success, asks: 1}
