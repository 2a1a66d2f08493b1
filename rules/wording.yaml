# How the app and `idro run` say things to the household (idro_tui/wording.py reads this file).
# A {role} is filled from the command's reading; a part in [brackets] is left out when a role
# in it is empty. {object}: "the cup", "the can of coke"; {person}: "you" (the speaker) or the
# name the household calls them; {place}: the room the task is about; {destination}: where to.

# The command said back, one sentence per task category (a taught category: `default`).
tasks:
  Carrying: "I will bring {person} {object}[ from the {place}]"
  Throwing: "I will throw {object} away"
  Vacuuming: "I will vacuum the {place}"
  OpeningDoor: "I will open the {place} door"
  ClosingDoor: "I will close the {place} door"
  Guiding: "I will take {person}[ to the {place}]"
  Pushing: "I will push {object}[ to the {destination}]"
  Pulling: "I will pull {object} closer"
  PuttingAway: "I will put {object} away[ on the {destination}]"
  Searching: "I will look for {object}[ in the {place}]"
  default: "I will do the {task} task you taught me"

# A learned or written preference (users.yaml, preferences.yaml) in words: the key's parts after
# its kind are {1}, {2}, ...; {value} is its value.
preferences:
  accept-state: "you accept a {value} when you ask for a {2} of {1}"
  consent: "you agree to {1} in the {2}"
  word: "by '{1}' you mean: {value}"
  thing: "by '{1}' you mean the {value}"
  declined: "by '{1}' you do not mean: {value} (you said no)"
  confirmed: "by '{1}' you mean: {value} (you said yes when I asked)"

# What the user can do after a run that did not succeed: the first entry whose `when` (a regular
# expression, case-insensitive) is found in the reason; `outcome` limits an entry to one outcome.
hints:
  - when: "not understood|did not know what|did not understand"
    say: "Say it another way (e.g. 'bring me the cup'), or teach me: 'teach: water the plant'."
  - when: "no path|in the way|blocked|stuck"
    say: "Clear the way and ask again; Ctrl+W puts the house back as it was."
  - when: "got no answer|got no steps|cancelled"
    say: "Ask again when you are ready."
  - outcome: failed
    say: "You can ask again; Ctrl+W puts the house back as it was."
