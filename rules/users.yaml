# The default household: the user model's profiles (BRIEF section 2). A domain expert edits
# this file; engine/reuse/users.py loads it. Learned preferences live in the user's state directory
# (preferences.yaml beside their case base) and overlay the ones here.
#
# id:          the profile id a scenario's `user:` or `idro --user` names
# age:         years, or null when unknown (a guest)
# relation:    to the household; "child" and "guest" also choose the user model's manners
# preferences: key -> value, e.g. "accept-state:coke:glass": can (a can is fine for a glass)
# manner:      optional override of the hand-over manner (normally | politely | carefully)
users:
  - {id: father,      name: Father,      age: 45,   relation: father,      preferences: {}}
  - {id: mother,      name: Mother,      age: 43,   relation: mother,      preferences: {}}
  - {id: son,         name: Son,         age: 20,   relation: son,         preferences: {}}
  - {id: daughter,    name: Daughter,    age: 8,    relation: child,       preferences: {}}
  - {id: grandmother, name: Grandmother, age: 78,   relation: grandmother, preferences: {}}
  - {id: guest,       name: Guest,       age: null, relation: guest,       preferences: {}}
