# Opening a door (a sub-task of Table 1 as a whole task).
name: open_door
description: "Open the bedroom door"
user: grandmother
context: {location: living_room, time: "11:00", noise: calm}
world: {base: closed_door, people: {grandmother: {room: living_room, position: [3.5, 1.6], yaw: 0}}}
turns:
  - say: Open the bedroom door
expect: {outcome: success}
