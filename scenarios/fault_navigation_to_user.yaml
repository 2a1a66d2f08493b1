# Fig. 7 step 17: navigating to the user fails once; re-plan the path (16).
name: fault_navigation_to_user
description: "Navigation to the user fails once; the path is re-planned"
user: son
context: {location: bedroom, time: "01:00", noise: calm}
world: {base: default, people: {son: {room: bedroom, position: [2.9, 6.5], yaw: -90}}}
faults:
  - {action: Navigation, value: user, times: 1}
turns:
  - say: Bring me a coke
  - answer: A can of coke is also O.K.
expect: {outcome: success, asks: 1}
