# (Keys and the words yes/no are quoted or renamed: YAML 1.1 reads a bare yes/no as a boolean.)
# How engine/understand/answers.py reads a user's plain-words answer to a question: a polarity (yes, no
# or unknown) and the value it names, if any. Phrases are matched before single words, so
# "no problem" is a yes and "not ok" a no. Lower case; "o.k." is read as "ok".
affirmative:
  phrases: ["no problem", "not a problem", "why not", "of course", "go ahead", "go on",
            "please do", "that's fine", "that is fine", "is fine", "is ok", "also ok",
            "that works", "sounds good", "all right", "try again", "do it"]
  words: ["yes", yeah, yep, yup, sure, ok, okay, fine, alright, good, great, certainly,
          absolutely, please, correct, right, "y", agreed, anyway]
negative:
  phrases: ["not ok", "not fine", "not good", "no thanks", "no thank you", "rather not",
            "do not", "don't", "never mind", "i'd rather", "i would rather", "would rather",
            "i'd prefer", "i prefer", "would prefer", "instead"]
  words: ["no", nope, nah, not, never, stop, cancel, wrong, "n", dont, rather, prefer]
# Words that name an alternative ("I'd rather have a glass"): when the value they name is not
# the one offered, the answer is a no to the offer.
preference_markers: [rather, prefer, instead]
# Words for values an answer may name, mapped to their canonical value; engine/reuse/models.py adds
# the world's object kinds and states and the question's options.
values:
  can: can
  cans: can
  tin: can
  glass: glass
  glasses: glass
  bottle: bottle
  bottles: bottle
  cup: cup
  cups: cup
  mug: cup
  box: box
  carton: box
