# The retrieval feature model (the paper's Fig. 4): what a case is compared on, and how much
# each feature counts. A user's case base directory may hold its own features.yaml.
#
# Per feature:
#   name        the query's key (engine/understand/query.py Query.features()) and, for `source: context`,
#               the CONTEXTINFORMATION feature's name on the case (case-insensitive)
#   type        string | float | integer | boolean | time
#   weight      the domain expert's weight w_i (> 0)
#   source      context | task_category | handling_object | object_state
#               (where the case's value comes from: CONTEXTINFORMATION, CTASKCATEGORY,
#               CHANDLINGOBJECT, COBJECTSTATE)
#   range       numbers: the span a difference is divided by (local distance |a-b|/range,
#               clipped to 1); time: "HH:MM", the span of a full difference (times of day are
#               cyclic: 23:30 and 00:30 are one hour apart)
#   missing     max    -> local distance 1 when one side has no value (0 when neither has)
#               ignore -> the feature's weight is dropped for that pair (a command that does
#                         not say where, or in what, is not a mismatch: Target and State)
#   vocabulary  strings: lexicon sections (rules/lexicon.yaml) that canonicalise the value
#               (synonyms, plurals, spelling); a misspelt value maps to the nearest known one
#   similar     strings: [a, b, distance] pairs in [0, 1] (symmetric); unlisted pairs of
#               different values are 1, equal values 0
#
# Global distance: sqrt(sum w_i d_i^2) / sqrt(sum w_i), in [0, 1].

features:
  - name: Location
    type: string
    weight: 3
    source: context
    missing: max
    vocabulary: [rooms, places]
    similar: &rooms
      - [kitchen, dining_room, 0.3]
      - [living_room, dining_room, 0.4]
      - [living_room, hallway, 0.5]
      - [bedroom, bathroom, 0.6]
      - [bedroom, study, 0.6]

  - name: Identity
    type: string
    weight: 3
    source: context
    missing: max
    vocabulary: [persons]
    similar:
      - [father, mother, 0.3]
      - [son, daughter, 0.3]
      - [grandmother, grandfather, 0.3]
      - [father, son, 0.5]
      - [mother, daughter, 0.5]
      - [father, grandfather, 0.5]
      - [mother, grandmother, 0.5]

  - name: Time
    type: time
    weight: 3
    source: context
    missing: max
    range: "12:00"

  - name: TaskCategory
    type: string
    weight: 5
    source: task_category
    missing: max
    vocabulary: [tasks]
    # Opposite goals (open/close, push/pull) are deliberately not similar: no rule turns
    # a closing case into an opening one, so such a case must never be the nearest.
    similar:
      - [Carrying, PuttingAway, 0.6]
      - [Carrying, Searching, 0.7]

  - name: Target
    type: string
    weight: 3
    source: context
    missing: ignore
    vocabulary: [rooms, places]
    similar: *rooms

  - name: Object
    type: string
    weight: 5
    source: handling_object
    missing: max
    vocabulary: [objects, states]
    similar:
      - [coke, juice, 0.4]
      - [coke, water, 0.5]
      - [coke, beer, 0.4]
      - [juice, water, 0.4]
      - [juice, milk, 0.4]
      - [coffee, tea, 0.3]
      - [cup, glass, 0.3]
      - [can, bottle, 0.4]
      - [book, newspaper, 0.5]

  - name: State
    type: string
    weight: 3
    source: object_state
    missing: ignore
    vocabulary: [states]
    similar:
      - [cup, glass, 0.2]
      - [can, bottle, 0.3]
      - [can, glass, 0.5]
      - [bottle, glass, 0.4]
      - [can, cup, 0.5]
      - [bottle, cup, 0.5]

  - name: Noise
    type: string
    weight: 2
    source: context
    missing: max
    vocabulary: [noise]
    similar:
      - [calm, normal, 0.5]
      - [normal, noisy, 0.5]
