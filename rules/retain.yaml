# Retain (the paper's step 20), read by engine/retain/: what a domain expert may tune.

# Two cases of one task closer than this (the retrieval's distance, 0..1) are near-copies:
# retrieval hardly tells them apart. `idro cases stats` counts them; a retained case never
# holds the same roles and steps as a stored case of its task (engine/retain/novelty.py).
near_copy: 0.1

# When a new case's id (its task's id_template in rules/lexicon.yaml) is taken, a suffix says
# what it does differently from the case holding the id; {value} is that value in words.
suffixes:
  person: "to {value}"         # who receives, is guided or found
  destination: "to {value}"    # where the object goes
  place: "in {value}"          # the Target room
  state: "{value}"             # the object's state (can, glass)
  grasp: "{value} grasp"       # cylinder grasp, box grasp
  added: "with {value}"        # a sub-task adaptation or repair added (with-open-door)
  removed: "without {value}"
  identity: "for {value}"      # who said it (the context's Identity)
  time: "{value}"              # the part of the day, from `periods` (at-night)
  location: "from {value}"     # where it was said
  noise: "when {value}"

# The parts of the day a suffix names a time by: [from, until) as HH:MM; the night wraps midnight.
periods:
  in the morning: ["06:00", "12:00"]
  in the afternoon: ["12:00", "18:00"]
  in the evening: ["18:00", "22:00"]
  at night: ["22:00", "06:00"]
