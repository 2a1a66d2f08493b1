# The learning-curve benchmark's sequence (sweeps/learning.py, issue 13; bench/learning.py
# is its command line). A seeded sequence of household commands, run in order on one session and
# one case base: most are drawn from the generality grid (generality_grid.yaml: mixed speakers,
# rooms, times, objects and phrasings), and a few name tasks no shipped case covers, each with the
# demonstration the user gives when the robot asks to be taught.
#
# Keys:
#   commands     the sequence's length
#   teach_before the first command of every taught task comes before this position (1-based), so
#                the sequence's second half can show what was learned in its first
#   routine      a household repeats itself: its habits are grid runs (a task, what it acts on, who
#                asks, from which room), each said again in a fresh phrasing at a fresh time
#                  habits:  how many (drawn from the grid with the seed; `pinned` ones first)
#                  share:   the share of the grid commands that are habits; the rest are one-off
#                           grid draws
#                  pinned:  habits every seed has, as grid fields (category, obj, door, room,
#                           person, speaker, location; "" = none)
#   answers      how the householder answers (Householder in learning.py):
#                  default: the reply to a question (a confirmation, "is a can O.K.?", try again?)
#                  limit:   questions answered per command; the next gets no answer (the run ends)
#   taught       per task no shipped case covers:
#                  category:      the task category the robot gives it (rules/teach.yaml categories)
#                  phrasings:     how the household says it; the first is said when it is new
#                  demonstration: the steps the user types when the robot asks to be taught
#                  commands:      how many commands of the sequence are this task
commands: 100
teach_before: 40
answers: {default: "yes", limit: 6}

routine:
  habits: 12
  share: 0.8
  pinned:
    # Fig. 7: the son asks for a coke from the bedroom; the shipped case is for a glass, the
    # house has a can (the one shipped case whose object state the house lacks)
    - {category: Carrying, obj: coke, person: "", speaker: son, location: bedroom}

taught:
  water_plant:
    category: Watering
    phrasings:
      - "water the plant"
      - "water the plants"
      - "please water the plant"
      - "water the plant please"
    demonstration: [find the watering can, grasp it, go to the plant, pour water, put the can back]
    commands: 5
  recycle_bottle:
    category: Recycling
    phrasings:
      - "recycle the water bottle"
      - "recycle the bottle of water"
      - "please recycle the water bottle"
      - "recycle the water bottle please"
    demonstration: [find the water bottle, grasp it, throw it into the wastebasket]
    commands: 5
  set_table:
    category: Setting
    phrasings:
      - "set the table"
      - "set the table please"
      - "please set the table"
      - "set the kitchen table"
    demonstration: [find the cup, grasp it, go to the kitchen table, put it down]
    commands: 5
