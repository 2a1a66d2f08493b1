# The generality benchmark's grid (sweeps/generality.py, issue 12; bench/generality.py
# is its command line): every task category of the shipped cases x every fitting object, door,
# room and person of the default world x every household member as the speaker x the three
# rooms x four times of day x four or more phrasings per category. draw_runs takes a seeded,
# stratified sample from it.
#
# Keys:
#   speakers   profile ids (rules/users.yaml); each run's speaker is the session's user
#   rooms      where the speaker is (context.location; the speaker is placed there in the world)
#   times      context.time, HH:MM
#   spots      per room, free floor spots [x, y, yaw] a person may stand on (the first for the
#              speaker, the next for a second person in the same room); clear of furniture
#   words      how a command may name each thing:
#                objects.KIND: {id: world object id, a: [...], the: [...]} fill {a_obj}/{the_obj}
#                doors.ID: [...] fill {door}; rooms.ID: [...] fill {room}; persons.ID: [...] fill {person}
#   categories per task category: the fitting objects / doors / rooms / persons (ids above), the
#              phrasing templates (slots {a_obj} {the_obj} {door} {room} {person}), and:
#                closed_door: true       the named door starts closed (opening an open door tests nothing)
#                away_from_room: true    the one to guide (the speaker, or {person}) is not already in {room}
#   answers    the scripted replies, in order (agreeable: every question gets a yes)
speakers: [father, mother, son, daughter, grandmother, guest]
rooms: [living_room, kitchen, bedroom]
times: ["08:00", "14:00", "19:30", "23:40"]
answers: ["yes", "yes", "yes", "yes"]

spots:
  living_room: [[3.5, 1.6, 0], [1.3, 1.6, 90], [3.0, 1.2, 90]]
  kitchen: [[6.3, 1.0, 90], [7.4, 0.6, 90], [5.9, 0.6, 90]]
  bedroom: [[2.9, 6.5, -90], [4.4, 6.0, 180], [2.6, 7.5, -90]]

words:
  objects:
    coke:
      id: coke_can
      a: [a coke, a can of coke, a coca-cola]
      the: [the coke can, the coke, the can of coke]
    water:
      id: water_bottle
      a: [some water, a bottle of water, a water bottle]
      the: [the water bottle, the bottle of water, the water]
    cup:
      id: cup
      a: [a cup, a mug]
      the: [the cup, the mug]
    book:
      id: book
      a: [a book, my book]
      the: [the book, my book, the novel]
    watering_can:
      id: watering_can
      a: [the watering can, a watering can]
      the: [the watering can]
    chair:
      id: chair
      a: [a chair]
      the: [the chair]
  doors:
    bedroom: [bedroom]
    kitchen: [kitchen]
  rooms:
    living_room: [living room, lounge]
    kitchen: [kitchen]
    bedroom: [bedroom]
  persons:
    father: [dad, father]
    mother: [mom, mother]
    son: [the son, the boy]  # not "my son": the grandmother's son is the father
    daughter: [the daughter, the girl]
    grandmother: [grandma, grandmother]
    guest: [the guest, our visitor]

categories:
  Carrying:
    objects: [coke, water, cup, book, watering_can, chair]
    persons: [father, mother, son, daughter, grandmother, guest]
    templates:
      - "Bring me {a_obj}"
      - "Could you get me {the_obj}?"
      - "I'd like {a_obj} please"
      - "Can I have {a_obj}?"
      - "fetch {the_obj} for me"
      - "hand me {the_obj}"
      - "Bring {a_obj} to {person}"
  Throwing:
    objects: [coke, water, cup]
    templates:
      - "Throw {the_obj} in the trash"
      - "Get rid of {the_obj}"
      - "Put {the_obj} in the bin"
      - "throw away {the_obj}"
      - "Could you throw {the_obj} into the wastebasket?"
  Vacuuming:
    rooms: [living_room, kitchen, bedroom]
    templates:
      - "Vacuum the {room}"
      - "Hoover the {room}"
      - "Clean the {room} floor"
      - "Could you vacuum the {room} please?"
  OpeningDoor:
    doors: [bedroom, kitchen]
    closed_door: true
    templates:
      - "Open the {door} door"
      - "Could you open the {door} door?"
      - "Please open the {door} door for me"
      - "open the door to the {door}"
  ClosingDoor:
    doors: [bedroom, kitchen]
    templates:
      - "Close the {door} door"
      - "Shut the {door} door"
      - "Could you close the {door} door?"
      - "Please shut the door to the {door}"
  Guiding:
    rooms: [living_room, kitchen, bedroom]
    persons: [father, mother, son, daughter, grandmother, guest]
    away_from_room: true
    templates:
      - "Guide me to the {room}"
      - "Take me to the {room}"
      - "Show me the way to the {room}"
      - "Walk me to the {room}"
      - "Lead {person} to the {room}"
  Pushing:
    objects: [coke, water, cup, book, watering_can, chair]
    templates:
      - "Push {the_obj}"
      - "Push {the_obj} away"
      - "Could you push {the_obj} aside?"
      - "Shove {the_obj} away"
  Pulling:
    objects: [coke, water, cup, book, watering_can, chair]
    templates:
      - "Pull {the_obj} towards me"
      - "Pull {the_obj} closer"
      - "Could you pull {the_obj} over here?"
      - "Drag {the_obj} towards me"
  PuttingAway:
    objects: [coke, water, cup, book, watering_can, chair]
    templates:
      - "Put {the_obj} away"
      - "Tidy up {the_obj}"
      - "Could you put {the_obj} back on the shelf?"
      - "Please put away {the_obj}"
  Searching:
    objects: [coke, water, cup, book, watering_can, chair]
    persons: [father, mother, son, daughter, grandmother, guest]
    templates:
      - "Find {the_obj}"
      - "Where is {the_obj}?"
      - "Where did I leave {the_obj}?"
      - "Can you look for {the_obj}?"
      - "Where is {person}?"
      - "Can you find {person} for me?"
