# The default household: the user model's profiles (BRIEF section 2). A domain expert edits
# this file; engine/reuse/users.py loads it. Learned preferences live in the user's state directory
# (preferences.yaml beside their case base) and overlay the ones here.
#
# id:          the profile id a scenario's `user:` or `idro --user` names
# age:         years, or null when unknown (a guest)
# relation:    to the household; "child" and "guest" also choose the user model's manners
# preferences: key -> value, e.g. "accept-state:coke:glass": can (a can is fine for a glass)
# manner:      optional override of the hand-over manner (normally | politely | carefully)
# sex:         m | f (what "he", "my brother", "the young man" agree with); omit when unknown
# spouse:      the id of their husband or wife in the household
# parents:     the ids of their parents in the household. With spouse, this is the household
#              graph that kinship said relative to the speaker is read on (rules/lexicon.yaml
#              `kinship`): the father's "my mother" is the grandmother, the daughter's "my brother"
#              the son, the grandmother's "my daughter-in-law" the mother.
users:
  - {id: father,      name: Father,      age: 45,   relation: father,      sex: m, spouse: mother, parents: [grandmother], preferences: {}}
  - {id: mother,      name: Mother,      age: 43,   relation: mother,      sex: f, spouse: father, preferences: {}}
  - {id: son,         name: Son,         age: 20,   relation: son,         sex: m, parents: [father, mother], preferences: {}}
  - {id: daughter,    name: Daughter,    age: 8,    relation: child,       sex: f, parents: [father, mother], preferences: {}}
  - {id: grandmother, name: Grandmother, age: 78,   relation: grandmother, sex: f, preferences: {}}
  - {id: guest,       name: Guest,       age: null, relation: guest,       preferences: {}}
