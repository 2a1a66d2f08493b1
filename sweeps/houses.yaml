# The houses benchmark's grid (sweeps/houses.py, issue 24; bench/houses.py is its command line):
# every task category x every fitting object, door, room and person of a house x a few speakers
# x two times, in plain template phrasings: the house is what is measured, not the words.
#
# Keys:
#   speakers     how many of the house's people speak (the first N by id); each in their room
#   times        context.time, HH:MM
#   lift_kg      an object heavier than this is only pushed and pulled, never carried
#   persons      how a command names a household member
#   categories   per task category: `over` (objects, pushables, doors, closed_doors, rooms,
#                people_rooms, people: what its runs are made of), the effect the judge checks
#                (sweeps/heldout.py EFFECTS) and the templates, by the slots {the_obj} {door}
#                {room} {person}; `me:` the template used when the person is the speaker
speakers: 3
times: ["10:00", "19:30"]
lift_kg: 1.5
persons:
  father: dad
  mother: mum
  son: the son
  daughter: the daughter
  grandmother: grandma
  guest: the guest
categories:
  Carrying:    {over: objects, effect: handed, template: "Bring me {the_obj}"}
  Throwing:    {over: objects, effect: thrown, template: "Throw {the_obj} in the wastebasket"}
  PuttingAway: {over: objects, effect: put_away, template: "Put {the_obj} away"}
  Searching:   {over: objects, effect: found, template: "Find {the_obj}"}
  FindingPerson: {over: people, effect: found, template: "Where is {person}?"}
  ClosingDoor: {over: doors, effect: door_closed, template: "Close {door}"}
  OpeningDoor: {over: closed_doors, effect: door_open, template: "Open {door}"}
  Vacuuming:   {over: rooms, effect: vacuumed, template: "Vacuum the {room}"}
  Guiding:     {over: people_rooms, effect: guided, template: "Take {person} to the {room}",
                me: "Take me to the {room}"}
  Pushing:     {over: pushables, effect: pushed, template: "Push {the_obj} away"}
  Pulling:     {over: pushables, effect: pulled, template: "Pull {the_obj} closer"}
