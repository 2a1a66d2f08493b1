# (Keys and the words yes/no are quoted or renamed: YAML 1.1 reads a bare yes/no as a boolean.)
# How engine/understand/answers.py reads a user's plain-words answer to a question: a polarity (yes, no
# or unknown) and the value it names, if any. Lower case; "o.k." is read as "ok".
#
# How the sections combine (engine/understand/answers.py says it in full):
# - An answer is read clause by clause: a comma, ";", ":", ".", "!", "?" or a word of
#   `clause_breaks` ends one ("yes, but not the can"). The last clause that says yes or no
#   decides ("no, a can is fine" -> yes; "ok, stop" -> no).
# - The longest phrase of any section wins where phrases overlap, so "no problem" is a yes,
#   "not ok" a no, "not sure" unclear and "don't mind" a yes.
# - A yes word right after a `negators` word, or right before one, is a no: "not ready",
#   "isn't fine", "absolutely not", "of course not".
# - `unclear` anywhere makes the whole answer unclear (the robot asks again): a hedge
#   ("not sure") or a request to hear the question again ("can you repeat that").
# - A value named where a negative reaches it is refused ("not the can", "the can is not ok",
#   "I don't want the can"); refusing the offered value is a no.
affirmative:
  phrases: ["no problem", "not a problem", "no worries", "why not", "of course", "go ahead",
            "go on", "please do", "that's fine", "that is fine", "is fine", "is ok", "also ok",
            "that works", "sounds good", "all right", "try again", "do it", "not bad",
            "i think so", "i guess so", "fair enough"]
  words: ["yes", yeah, yep, yup, sure, ok, okay, fine, alright, good, great, certainly,
          absolutely, definitely, please, correct, right, "y", agreed, anyway, ready, perfect]
# Indifference gives the robot leave: a yes ("I don't mind", "it doesn't matter"). Naming
# another value still decides ("I don't mind, but I'd rather have a glass" is a no).
indifferent:
  phrases: ["don't mind", "do not mind", "dont mind", "wouldn't mind", "would not mind",
            "doesn't matter", "does not matter", "doesnt matter", "no matter", "don't care",
            "do not care", "dont care", "either is fine", "either one", "either way",
            "either will do", "either is ok", "any is fine", "any will do", "any one",
            "anything is fine", "anything will do", "whatever you like", "whatever you want",
            "whatever you think", "as you like", "as you wish", "up to you", "your choice",
            "your call", "you choose", "you decide", "i'm easy", "both are fine"]
  words: [whatever, whichever, either]
negative:
  phrases: ["not ok", "not fine", "not good", "no thanks", "no thank you", "rather not",
            "do not", "don't", "never mind", "not really", "not at all", "not now", "not yet",
            "of course not", "absolutely not", "certainly not", "definitely not", "surely not",
            "better not", "no way", "please don't", "please do not"]
  words: ["no", nope, nah, not, never, stop, cancel, wrong, "n", dont, "isn't", isnt, "aren't",
          "won't", wont, "shouldn't", "can't", cannot, "didn't", "doesn't", "wasn't"]
# Words that turn a yes word next to them into a no ("not ready", "certainly not").
negators: [not, never, "isn't", isnt, "aren't", "won't", wont, "can't", cannot, "don't", dont,
           "doesn't", "wasn't", "no"]
# Unclear: the answer says neither yes nor no, whatever else it says; the robot asks again.
unclear:
  # hedges and uncertainty
  phrases: ["not sure", "not too sure", "not so sure", "not quite sure", "not really sure",
            "not entirely sure", "not certain", "not too certain", "don't know", "do not know",
            "dont know", "don't really know", "do not really know", "no idea", "no clue",
            "not a clue", "can't say", "cannot say", "hard to say", "who knows", "let me think",
            "can't decide", "cannot decide", "i wonder", "i have no idea",
            # a question back, or a request to hear the question again
            "say again", "say that again", "come again", "what did you say", "what was that",
            "what do you mean", "didn't hear", "did not hear", "didn't catch", "did not catch",
            "didn't understand", "did not understand", "don't understand", "do not understand",
            "one more time", "beg your pardon", "i beg your pardon"]
  words: [unsure, uncertain, dunno, repeat, pardon, huh]
# Words that end a clause, as a comma does ("yes but not the can").
clause_breaks: [but, though, although, however]
# Phrases and words that name an alternative ("I'd rather have a glass"): a value they reach is
# the one wanted; when it is not the one offered, the answer is a no to the offer. Alone
# ("I'd rather not") they are a no.
preference_markers: [rather, prefer, instead, "i'd rather", "i would rather", "would rather",
                     "i'd prefer", "i prefer", "would prefer", "rather have"]
# A value word followed by one of these is a verb, not the value: "can you repeat that",
# "can I have a glass".
modal_subjects: [you, i, we, they, he, she]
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
