# The shipped tasks the fault campaign (sweeps/faults.py) drives, one command each.
# Each was checked with `idro retrieve "SAY"` against the shipped case library.
# Keys: id; say (the command); user (a profile in rules/users.yaml); context (location, time);
# world (a world name or a mapping with `base:`, as in a scenario); objects (world object ids the
# task handles: the targets of moved_object / missing_object faults); doors (door ids the task
# works on: stuck_door targets); rooms (where moved objects and blocked paths may go).
rooms: [living_room, kitchen, bedroom]
# Spots on furniture tops an object may be moved to ([x, y, z] of its centre; z is generous,
# the object drops onto the top).
spots:
  - [6.9, 3.6, 0.9]     # kitchen table
  - [8.7, 1.8, 1.05]    # kitchen counter
  - [2.5, 2.6, 0.6]     # coffee table
  - [0.3, 3.6, 0.95]    # shelf
tasks:
  - id: bring-coke
    say: Bring me a coke
    user: son
    context: {location: bedroom, time: "01:00"}
    world: {base: default, people: {son: {room: bedroom, position: [2.9, 6.5], yaw: -90}}}
    objects: [coke_can]
  - id: bring-cup
    say: Bring me a cup
    user: grandmother
    context: {location: living_room, time: "10:00"}
    world: {base: default, people: {grandmother: {room: living_room, position: [3.5, 1.6], yaw: 0}}}
    objects: [cup]
  - id: bring-book
    say: Bring me the book
    user: father
    context: {location: bedroom, time: "21:00"}
    world: default
    objects: [book]
  - id: bring-water
    say: Bring me water
    user: daughter
    context: {location: bedroom, time: "20:00"}
    world: {base: default, people: {daughter: {room: bedroom, position: [2.9, 6.5], yaw: -90}}}
    objects: [water_bottle]
  - id: throw-can
    say: Throw the coke can into the wastebasket
    user: father
    context: {location: bedroom, time: "21:00"}
    world: default
    objects: [coke_can]
  - id: open-door
    say: Open the bedroom door
    user: grandmother
    context: {location: living_room, time: "11:00"}
    world: {base: closed_door, people: {grandmother: {room: living_room, position: [3.5, 1.6], yaw: 0}}}
    doors: [bedroom]
  - id: close-door
    say: Close the bedroom door
    user: father
    context: {location: bedroom, time: "21:00"}
    world: default
    doors: [bedroom]
  - id: vacuum
    say: Vacuum the living room
    user: father
    context: {location: bedroom, time: "16:00"}
    world: default
  - id: guide-guest
    say: Guide me to the kitchen
    user: guest
    context: {location: living_room, time: "18:30"}
    world: {base: default, people: {guest: {room: living_room, position: [3.5, 1.6], yaw: 0}}}
  - id: push-book
    say: Push the book away
    user: father
    context: {location: living_room, time: "16:00"}
    world: default
    objects: [book]
  - id: pull-cup
    say: Pull the cup closer
    user: father
    context: {location: kitchen, time: "16:00"}
    world: default
    objects: [cup]
  - id: put-away-cup
    say: Put the cup away
    user: father
    context: {location: kitchen, time: "16:00"}
    world: default
    objects: [cup]
  - id: put-away-book
    say: Put the book away
    user: father
    context: {location: living_room, time: "16:00"}
    world: default
    objects: [book]
  - id: vacuum-at-night
    say: Vacuum the living room
    user: father
    context: {location: bedroom, time: "01:00"}   # the interaction model asks first
    world: default
  - id: hot-tea-child
    say: Bring me a hot tea
    user: daughter
    context: {location: living_room, time: "16:00"}   # the needs model refuses
    world:
      base: default
      people: {daughter: {room: living_room, position: [3.5, 1.6], yaw: 0}}
      objects:
        - {id: tea_cup, kind: tea, state: cup, shape: cylinder, on: kitchen_table, position: [6.9, 3.5],
           size: [0.04, 0.05], mass: 0.3, hot: true, color: [0.55, 0.35, 0.20]}
    objects: [tea_cup]
