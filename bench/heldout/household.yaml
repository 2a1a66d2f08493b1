# The held-out corpora's household (bench/heldout.py): where people usually are, and the words the
# household itself uses when it answers the robot's questions (the oracle user). This describes the
# people, not the robot: nothing here is read by the engine.
world: default
usual_rooms:
  father: bedroom
  son: bedroom
  daughter: bedroom
  mother: living_room
  grandmother: living_room
  guest: living_room
# Free floor spots per room [x, y, yaw] where the harness stands the household; the speaker is
# placed by the robot's own free-spot finder (SimRobot.place_person), as the app places them
spots:
  living_room: [[3.5, 1.6, 0], [1.3, 1.6, 90], [3.0, 1.2, 90]]
  kitchen: [[6.3, 1.0, 90], [7.4, 0.6, 90], [5.9, 0.6, 90]]
  bedroom: [[2.9, 6.5, -90], [4.4, 6.0, 180], [2.6, 7.5, -90]]

# How the household recognises a thing, a room, a person or a task in what the robot says.
words:
  objects:
    coke: [coke, coca-cola, cola]
    cup: [cup, mug]
    water: [water bottle, bottle of water, water]
    watering_can: [watering can]
    book: [book, novel]
    chair: [chair]
  rooms:
    living_room: [living room, lounge, sitting room]
    kitchen: [kitchen]
    bedroom: [bedroom]
  doors:
    bedroom: [bedroom]
    kitchen: [kitchen]
  people:
    father: [father, dad, daddy]
    mother: [mother, mum, mom, mummy]
    son: [son, the boy]
    daughter: [daughter, the girl]
    grandmother: [grandmother, grandma, granny]
    guest: [guest, visitor]
  effects:
    handed: [bring, fetch, hand, give, carry, get you, get it]
    thrown: [throw, bin, trash, wastebasket, rubbish, get rid]
    vacuumed: [vacuum, hoover, clean]
    door_open: [open]
    door_closed: [close, shut]
    guided: [guide, lead, take you, take him, take her, show, walk]
    pushed: [push, shove]
    pulled: [pull, drag]
    put_away: [put away, put it away, put the, put them, tidy, shelf]  # "Shall I put the chair away?"
    found: [find, look for, search, where]
