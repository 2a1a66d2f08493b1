# IDRO's lexicon: the words a command may use and the canonical value each one means.
# Read by engine/understand/lexicon.py for understanding commands (engine/understand/command.py) and for
# canonicalising feature values before retrieval (engine/retrieve/similarity.py).
#
# Phrases are matched case-insensitively on whole words; "-" and "_" count as spaces, so
# "coca-cola", "coca cola" and "coca_cola" are one phrase. The longest phrase wins. A plural
# ("cokes", "glasses") falls back to its singular. Every canonical key is a phrase too.

fuzzy:
  # A word the lexicon does not know is read as the nearest known word when their
  # normalised OSA (Damerau-Levenshtein) similarity is at least `min_similarity`
  # (one typo in a five-letter word: 0.8; "brnig" -> "bring"), and only for words of at
  # least `min_length` letters (short words have too many neighbours). Each such reading is
  # reported as a note. Feature values use `value_similarity` the same way.
  min_similarity: 0.75
  value_similarity: 0.75
  min_length: 4

# Longer commands are cut (a note says so); nothing a user types reaches a regex or CLIPS uncut.
max_command_chars: 500

# Politeness and filler carry no meaning for the task; they are skipped.
polite: [please, pls, plz, could you, can you, would you, will you, kindly, i want, i would like,
         i'd like, id like, i need, i wish, for me, thanks, thank you, hey, robot, idro, now,
         quickly, go and, go, ok, okay, and, then, just, also, right away, dear, darling,
         would you mind, do you mind, could you please, i'd love, i would love, maybe, perhaps,
         buddy, mate, sweetie, honey, if you can, when you can, for a moment, a bit, apologies,
         cheers, ta, ever so much]
fillers: [me, us, myself, a, an, the, some, my, our, your, his, her, of, up, here, there, with, over,
          little, bit, real, quick, this way, that way, this room, in here]
# A command naming no object but one of these ("bring me that") is understood with an empty
# object; the caller asks which.
deictic: [that, this, it, those, these, them, one, something]

prepositions:
  destination: [to, into, onto, towards, toward, inside, "in to"]
  source: [from, out of]
  # "in/on/at" mean the destination for some tasks ("put the can in the bin") and where
  # the task happens for others ("bring me the book in the kitchen"): see `in_means`.
  at: [in, "on", at, near, by]

# Task categories (docs/architecture.md). Per task:
#   verbs     phrases that name it
#   frames    phrases that name it when no verb does ("I'd like some water", "can I have a coke")
#   needs     object | person | none | object_or_person  -- what the command must name
#   target    source | destination -- which named place fills the Target feature
#             (Carrying: where the object is, as in Fig. 2; Guiding: where to go)
#   in_means  target | destination -- how "in/on/at PLACE" is read
#   destination_template  optional; "door:{room}" makes "the bedroom door" door:bedroom
#   asks      how the robot offers the task when the command's verb is unknown ("Shall I throw
#             the cup away?"): {object} {person} ("you" for the speaker) {room} {door}
#   door_state  optional; the state of the doors the task acts on: "the door" said in a room
#               with several doors is the one in that state when only one is (close an open door)
#   traits    what kind of task it is, for the reader and role binding (`task_traits` below)
#   named_by_place  optional; a thing and this place with no verb name the task ("into the
#               bin with that can": Throwing; "the book onto the shelf": PuttingAway)
# Adding a category ("set the table") is an entry here (and its cases); no Python changes.
task_traits:
  delivers: "the thing is handed to a person: the one named, else the speaker"
  leads: "a person is led somewhere: the one named, else the speaker"
  searches: "a thing or a person is looked for; a person named is what is searched for"
  acquires: "it gets hold of a thing (fetches or finds it): 'and hand it to mum' goes on with that thing"
  moves: "the thing is moved along the floor; a direction-neutral verb takes its way from the particles"
  wish: "a wish naming a thing with no verb ('I could do with a coke') is a request for this task"
  on_thing: "offered when a command names only a thing ('ferry the book over')"
  on_room: "offered when a command names only a room"
  on_person: "offered when a command names only a person"
  others_things: "a thing said to be another member's ('my sister's book') is done only once the speaker confirms"
  never_at_people: "said of a person ('push my brother off the chair', 'throw the can at my son'), it is refused: the robot never does it to anyone"
tasks:
  Carrying:
    traits: [delivers, acquires, wish, on_thing]
    id_template: "bring [{state} of] {object} [to {person}]"
    asks: "bring {person} the {object}"
    # no thing named, but a person and a room they go to: "bring my wife to the bedroom" guides her there
    without_object: Guiding
    verbs: [bring, fetch, get, carry, hand me, give me, grab, deliver, pass me, give, hand, pass,
            bring over, get me, fetch me, bring back, ferry, take over, run over, hand over, pass over,
            go get, go fetch, retrieve, collect, let me have, send over, toss me, chuck me,
            bring along, get hold of]
    frames: [i'd like, id like, i would like, i want, i need, can i have, could i have, may i have,
             can i get, could i get, i'll have, ill have, i'd love, i would love, i fancy,
             could use, could do with, fancy, might i have, might i get, could we have, can we have,
             may we have, might we have,
             thirsty, trouble you for, bother you for, craving, dying for, long for]
    needs: object
    target: source
    in_means: target
  Throwing:
    traits: [on_thing, never_at_people, others_things]
    named_by_place: wastebasket
    id_template: "throw [{state} of] {object} [into {destination}]"
    asks: "throw the {object} away"
    verbs: [throw, toss, discard, throw away, throw out, get rid of, dispose of, chuck,
            chuck out, toss out, dump, ditch, junk, scrap, pitch, chuck away, toss away,
            dump out, do away with, throw in, toss in, chuck in, drop in, bin, trash]
    needs: object
    target: source
    in_means: destination
  Vacuuming:
    traits: [on_room]
    id_template: "vacuum {place}"
    asks: "vacuum the {room}"
    verbs: [vacuum, hoover, clean the floor, clean, vacuum clean, sweep, hoover up, vacuum up,
            do the floor, do the vacuuming, do the hoovering, run the vacuum, vac, hoovering,
            vacuuming, suck up, clean up, run the hoover, go over the floor]
    needs: none
    target: source
    in_means: target
    # nothing named: the room the speaker is in ("could you vacuum in here?")
    default_target: location
  OpeningDoor:
    id_template: "open {place} door"
    asks: "open the {door} door"
    verbs: [open, open up, throw open, prop open, swing open]
    needs: none
    target: source
    in_means: target
    destination_template: "door:{room}"
    door_state: closed
  ClosingDoor:
    id_template: "close {place} door"
    asks: "close the {door} door"
    verbs: [close, shut, pull to, push shut, pull shut, push to]
    needs: none
    target: source
    in_means: target
    destination_template: "door:{room}"
    door_state: open
  Guiding:
    traits: [leads, on_room]
    id_template: "guide {person} [to {place}]"
    asks: "take {person} to the {room}"
    verbs: [guide, lead, show the way, escort, accompany, walk, bring me to,
            show me the way, show me to, walk me, lead me, help me get to, help me to, usher,
            steer, conduct, see me to, get me to, lead the way, take me back]
    needs: none
    target: destination
    in_means: destination
  Pushing:
    traits: [moves, on_thing, never_at_people]
    id_template: "push [{state} of] {object} [to {destination}]"
    asks: "push the {object} away"
    verbs: [push, shove, push away, nudge, slide, slide away, scoot, move away, push aside,
            push back, budge, shift, shift away, edge away]
    needs: object
    target: source
    in_means: destination
  Pulling:
    traits: [moves, on_thing, never_at_people]
    id_template: "pull [{state} of] {object} closer"
    asks: "pull the {object} closer"
    verbs: [pull, drag, pull over, draw, pull closer, bring closer, tug, haul, draw closer,
            move closer, slide closer, slide over, pull toward, scoot closer, drag over]
    needs: object
    target: source
    in_means: destination
  PuttingAway:
    traits: [on_thing]
    named_by_place: shelf
    id_template: "put {object} away [on {destination}] [in {place}]"
    asks: "put the {object} away"
    verbs: [put away, put back, tidy, tidy up, place, store, return, clear away, stow, shelve,
            tidy away, file away, pack away, clear up]
    needs: object
    target: destination
    in_means: destination
  Searching:
    traits: [searches, acquires, on_thing, on_person]
    id_template: "find [{state} of] {object}"
    asks: "find the {object}"
    # no thing named, but a person and a room they go to: "help grandma find her way to the
    # kitchen" guides her there
    without_object: Guiding
    verbs: [find, where is, where are, where's, look for, search for, search, locate, seek, where,
            where did i leave, where did i put, have you seen, can you see, spot, track down,
            hunt for, hunt down, dig out, look around for, seen, whereabouts, check on, go find,
            got to, gone, ran off to, run off to, wandered off, have a look, take a look,
            have a look for, take a look for, check where, tell me where, let me know where,
            show me where]
    needs: object_or_person
    target: source
    in_means: target

# Words said after a verb the lexicon does not know that hint at its task, for the question the
# robot asks ("shift the book along": push it?); the strongest hint is asked first.
particles:
  closer: [Pulling]
  towards me: [Pulling]
  toward me: [Pulling]
  nearer: [Pulling]
  over here: [Pulling, Carrying]
  this way: [Pulling]
  my way: [Pulling]
  out of my way: [Pushing]
  out of our way: [Pushing]
  to me: [Carrying, Pulling]
  over to me: [Carrying, Pulling]
  for me: [Carrying]
  away: [Pushing, PuttingAway, Throwing]
  along: [Pushing]
  aside: [Pushing]
  out of the way: [Pushing]
  in the bin: [Throwing]
  into the bin: [Throwing]
  in the trash: [Throwing]
  on the shelf: [PuttingAway]
  back: [PuttingAway]
  where: [Searching]

# Closed word classes the reader consults (engine/understand/command.py):
#   requests           a task verb right after one is the task asked for ("... would you open it?")
#   light_verbs        "give the bedroom a vacuum": the task is the later verb said as a noun
#   sentence_openers   words that start a sentence without being its verb ("I could use a coke")
#   auxiliaries        never an unknown object's name ("where did the little one run off to")
#   person_adjectives  may stand between "my" and a kinship word ("my little sister")
word_classes:
  requests: [could you, would you, can you, will you, please, could you please, would you mind,
             do you mind, kindly]
  light_verbs: [give, have, do]
  sentence_openers: [i, im, id, ive, ill, we, you, he, she, they, it, its, there, theres, this, that,
                     what, is, are, some, any, one, sorry, oh, well, so, ah, um, excuse, hello, hi, gosh]
  auxiliaries: [did, does, do, is, are, was, were, has, have, had, got, gone, be, been, run, ran, off,
                went, get]
  # a clause after the request opening with one of these says why, not what ("..., she wants a
  # snack"; "... before I turn in"): engine/understand/command.py _without_reasons
  reason_openers: [she, he, they, we, i, im, ive, id, ill, shell, theyll, youll, itll, its, it,
                   theres, there, thats, my, our, his, her, nobody, everyone, everybody, dust, crumbs]
  # a clause after the request opening with a subject and "is" states how things are, whatever
  # its words ("open the bedroom door, it's rather close in here")
  statement_openers: [its, thats, theres, hes, shes, im, ive]
  copulas: [is, are, was, were, am, isnt, arent, wasnt, werent]
  # a task's word said after a copula (and any of `state_adverbs`) says how a thing is, not what
  # to do ("both doors are closed", "the coke is all gone"); after one of these only a state's
  # word does ("the kitchen door has blown shut"; "I haven't seen our visitor" still asks)
  perfect_auxiliaries: [has, have, had, hasnt, havent, hadnt]
  state_adverbs: [all, still, again, already, just, now, completely, fully, wide, been, got, left,
                  blown, slammed, banged, swung, fallen, being, always, never, quite, so, really,
                  totally, half]
  subjects: [she, he, they, we]  # ... also split a clause with no comma: "... kitchen she wants cookies"
  subordinators: [because, cause, cos, coz, since, before, after, while, so that, as soon as,
                  until, till, otherwise, or else]
  # never the name of an unknown thing or room said after the verb: when the task is done
  # ("vacuum in here later"), and the parts of any room ("vacum the floor in here": the room)
  # a correction said after a request ("bring me the cup, no wait, the water"): what follows
  # replaces the request, or the thing, room or person it names (engine/understand/command.py
  # corrected); longest first
  # a clause that starts with one of these and names no task, beside one that does, says what to
  # leave as it is ("open the kitchen door, leave the bedroom one"): it is left out
  leave_words: [leave, keep]
  corrections: [no wait, actually no, sorry i mean, i mean, i meant, or rather, scratch that,
                make that, no sorry, "no", actually, rather]
  # which way, never who: "take me back", "walk us through" (engine/understand/command.py _unknown_led)
  ways: [back, through, along, out, over, up, down, round, around, inside, outside, across, home,
         there, here, way, ahead, behind, forward, first, slowly, safely, carefully]
  time_words: [later, now, soon, today, tonight, tomorrow, first, afterwards, again, asap, please]
  room_surfaces: [floor, floors, carpet, carpets, rug, rugs, ground, tiles, mess, dust, dirt]
  # furniture with doors of its own, which the robot cannot open (it opens the house's doors, and
  # puts things on furniture, never inside it): "open the fridge", "put the coke in the fridge"
  # are refused before it moves (engine/cycle.py _missing); a house's own furniture id ending
  # in one of these ("kitchen_cupboard") is one too
  closed_furniture: [fridge, refrigerator, freezer, cupboard, cabinet, closet, wardrobe, drawer,
                     drawers, oven, microwave, dishwasher, washing_machine, safe]
  # "with the noisy machine": what the task is done with, never the thing or room it is done to
  instrumental: [with, using]
  # a two-word verb said around one of these is that verb ("suck it up", "clear them away")
  object_pronouns: [it, them, this, that, these, those, everything]
  # a modal next to a personal pronoun is the verb, not the container ("can u vacuum", "i can")
  modals: [can, could, will, would, shall, should, may, might, must]
  personal_pronouns: [i, u, you, ya, we, he, she, they, someone, somebody, anyone, anybody]
  # pronouns of nobody in particular: the robot asks who, never takes the person named before
  indefinite_people: [whoever, whoevers]
  # before a description, which end of the ages it means: "the older lady" is the oldest woman
  older_words: [older, oldest, elder, eldest, elderly]
  younger_words: [younger, youngest, little, small]
  person_adjectives: [little, big, older, younger, elder, baby, dear, darling, sweet, poor, old, young,
                      lovely, own]

# Verbs that move a thing without saying which way ("slide the book over closer to me"): the
# particles above decide between pushing and pulling when they name one.
direction_neutral: [slide, move, shift, scoot, nudge, budge, edge, inch, roll, wheel, drag over]

# A verb that means one task or another depending on what else the command names.
# `when` is checked in order: `has` a section (any value, or `value`) -> `task`.
ambiguous_verbs:
  take:
    default: Carrying
    when:
      - {has: places, value: wastebasket, task: Throwing}
      - {has: persons, without: objects, task: Guiding}
      - {has: kinship, without: objects, task: Guiding}  # "take me to my brother"
      # "take me to the kitchen": a room and nothing to carry
      - {has: rooms, without: objects, task: Guiding}
      # "take the cup to dad" is carrying; "take the cup to the kitchen" is putting it there
      - {has: persons, task: Carrying}
      - {has: rooms, task: PuttingAway}
  put:
    default: PuttingAway
    when:
      - {has: places, value: wastebasket, task: Throwing}
  move:
    default: Pushing
    when:
      - {has: rooms, without: objects, task: Guiding}
  show:
    default: Guiding
    when: []

# Pronouns that stand for a person named earlier in the session ("bring her the book" after
# "bring grandma a coke"): each lists the profile ids and relations (rules/users.yaml) it agrees
# with. A member whose id and relation no pronoun lists (the guest) agrees with every pronoun;
# an empty list agrees with anyone. Read as a person only where a person goes: right after the
# verb ("give him a coke"), after "to" or "for" ("take the cup to them").
pronouns:
  her: [grandmother, mother, daughter, sister, aunt]
  she: [grandmother, mother, daughter, sister, aunt]
  him: [father, son, grandfather, brother, uncle]
  he: [father, son, grandfather, brother, uncle]
  them: []
  # said of nobody in particular ("get the coke to whoever's visiting"): never the person
  # named before; the robot asks who (word_classes indefinite_people)
  whoever: []
  whoevers: []

# Object kinds (CHANDLINGOBJECT). A container named alone ("throw this can") is both the
# object and its state: object `can`, state `can` -- which drink it held is unknowable.
objects:
  coke: [cola, coca-cola, coca cola, soda, pepsi, soft drink]
  water: [mineral water, still water, sparkling water]
  juice: [orange juice, apple juice]
  milk: []
  coffee: []
  tea: []
  beer: []
  cup: [mug]
  glass: [tumbler]
  can: [tin]
  bottle: []
  book: [novel, paperback]
  remote: [remote control, tv remote, controller, clicker]
  newspaper: [paper, news paper, magazine]
  phone: [mobile, cellphone, cell phone, smartphone, telephone]
  keys: [key, car keys]
  glasses: [spectacles, reading glasses]
  medicine: [pills, tablets, medication]
  towel: []
  blanket: []
  apple: []
  snack: [biscuit, cookie, cookies]
  plate: [dish]
  trash: [rubbish, garbage, litter, waste]
  chair: []
  box: [carton]
  cart: [trolley]
  toy: [toys]
  ball: []
  pillow: [cushion]
  laundry: [clothes]
  door: []
  watering_can: [watering can]
  plant: [plants, flowers, flower]

# Object states / containers (COBJECTSTATE, CONTAINER).
states:
  can: [tin]
  glass: [tumbler]
  bottle: []
  cup: [mug]
  box: [carton]
  plate: [dish]
  bag: []
  # a door's state (OpeningDoor/ClosingDoor cases)
  open: [opened]
  closed: [shut]

rooms:
  # the household sleeps in the one bedroom: "my room" is it
  bedroom: [bed room, master bedroom, my room, our room, my bedroom]
  kitchen: [kitchenette]
  living_room: [living room, lounge, sitting room, family room, front room, parlour, parlor, den]
  dining_room: [dining room]
  bathroom: [bath room, toilet, restroom, washroom]
  hallway: [hall, corridor, entrance, entryway]
  study: [office]
  garage: []
  garden: [back garden, front garden, yard, backyard, lawn]
  attic: [loft]
  basement: [cellar]
  porch: [veranda, verandah]
  conservatory: [sunroom]
  utility_room: [utility room, laundry room, laundry]
  nursery: [playroom, play room]
  pantry: [larder]
  landing: [stairs, staircase, upstairs, downstairs]
  balcony: [terrace, patio]
  shed: []
  guest_room: [guest room, spare room, spare bedroom]

places:
  wastebasket: [bin, trash can, dustbin, waste basket, wastebin, waste bin, trash bin,
                garbage can, rubbish bin, trash, garbage, rubbish, wastepaper basket, litter bin,
                garbage bin, recycling, recycling bin]
  shelf: [bookshelf, book shelf, shelves, bookcase]
  door: []
  table: [dining table, coffee table, desk]
  sofa: [couch, settee]
  fridge: [refrigerator]
  bed: []
  cupboard: [cabinet, closet, wardrobe]
  user: []

persons:
  father: [dad, daddy, papa]
  mother: [mom, mum, mummy, mommy, mama]
  son: [boy]
  daughter: [girl]
  grandmother: [grandma, granny, nana, gran]
  grandfather: [grandpa, granddad, grandad]
  guest: [visitor, guests, visitors, friend]

# Kinship said relative to the speaker, read on the household graph of rules/users.yaml
# (engine/understand/kinship.py): "my wife", "my brother", "my mother-in-law". A word that is also
# a household name ("mum", "grandma": `persons`) is read as that name unless "my" or "our" comes
# before it: the father's "my mum" is the grandmother, anyone's "mum" the mother.
kinship:
  husband: {rel: spouse, sex: m, words: [hubby]}
  wife: {rel: spouse, sex: f, words: [missus, missis]}
  spouse: {rel: spouse, words: [partner, other half, better half]}
  mother: {rel: parent, sex: f, words: [mum, mom, mummy, mommy, mama, ma, mam]}
  father: {rel: parent, sex: m, words: [dad, daddy, papa, pa]}
  parent: {rel: parent, words: [parents, folks]}
  son: {rel: child, sex: m, words: [boy, lad]}
  daughter: {rel: child, sex: f, words: [girl]}
  child: {rel: child, words: [kid, kids, children]}
  brother: {rel: sibling, sex: m, words: [bro]}
  sister: {rel: sibling, sex: f, words: [sis]}
  sibling: {rel: sibling, words: [siblings]}
  grandmother: {rel: grandparent, sex: f, words: [grandma, granny, gran, nana, nan, grandmum, grandmom]}
  grandfather: {rel: grandparent, sex: m, words: [grandpa, granddad, grandad, gramps]}
  grandparent: {rel: grandparent, words: [grandparents]}
  grandson: {rel: grandchild, sex: m}
  granddaughter: {rel: grandchild, sex: f}
  grandchild: {rel: grandchild, words: [grandkid, grandkids, grandchildren]}
  mother_in_law: {rel: parent_in_law, sex: f, words: [mum in law, mom in law]}
  father_in_law: {rel: parent_in_law, sex: m, words: [dad in law]}
  daughter_in_law: {rel: child_in_law, sex: f}
  son_in_law: {rel: child_in_law, sex: m}
  aunt: {rel: parents_sibling, sex: f, words: [auntie, aunty]}
  uncle: {rel: parents_sibling, sex: m}

# People described rather than named, read on the household's ages and sexes: "the young man",
# "the little one", "the lady of the house" (`head_of_house` after it prefers who heads it: a
# spouse or a parent here). `pick` chooses among several: youngest | oldest.
descriptions:
  man: {sex: m, grown_up: true, words: [gentleman, guy, fellow, chap]}
  woman: {sex: f, grown_up: true, words: [lady]}
  young_man: {sex: m, pick: youngest, words: [young gentleman, young fellow, young lad]}
  old_man: {sex: m, grown_up: true, pick: oldest, words: [old gentleman, elderly gentleman]}
  young_woman: {sex: f, pick: youngest, words: [young lady]}
  old_woman: {sex: f, grown_up: true, pick: oldest, words: [old lady, elderly lady]}
  little_one: {grown_up: false, pick: youngest, words: [youngest, little girl, little boy, baby, tot]}
  eldest: {pick: oldest, words: [oldest]}
possessives: [my, our]
head_of_house: [of the house, of the household]

noise:
  calm: [quiet, silent, still]
  normal: [moderate, average]
  noisy: [loud, busy]

booleans:
  "true": ["yes", "on", "1", "y"]
  "false": ["no", "off", "0", "n"]

# A command whose task verb is negated is not carried out ("do not vacuum the kitchen"): the
# robot says it will not, and nothing moves (engine/understand/command.py `negation`).
# `before_verb`: phrases that, said right before the task verb (politeness may come between),
# negate it. `not_negations`: phrases ending there that look like one but are not ("don't
# forget to bring the coke" still brings it). Words are matched normalised: no apostrophes.
# In a command of several clauses (split at a comma, ";", "but", or "and" before a negation)
# a negated clause is left out when another clause names a task ("I don't want the can,
# bring me a glass" brings a glass); "bring me a coke, not a glass" is one thing, a coke.
negation:
  before_verb: [do not, dont, don't, never, not, no need to, there is no need to, theres no need to,
                you dont have to, you do not have to, you dont need to, you do not need to,
                you needn't, you neednt, need not, dont bother to, do not bother to, dont bother,
                i dont want you to, i do not want you to, i dont need you to, dont ever, do not ever,
                stop, quit, no more, not to, dont you dare, better not, forget about, never mind,
                you shouldnt, you should not, please dont, please do not, i dont want to, no longer]
  not_negations: [dont forget to, do not forget to, never forget to, dont forget, do not forget,
                  dont hesitate to, do not hesitate to, why not, dont fail to, do not fail to,
                  if not, not only]
