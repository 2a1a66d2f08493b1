# Teaching by text demonstration (engine/retain/teach.py): how plain-words steps such as
# "find the watering can", "grasp it", "go to the plant" become sub-tasks and atomic actions.
# A domain expert edits this file.

# A case farther than this from the command (normalised Fig. 4 distance, 0..1) is still reused
# when it is of the command's task -- role binding rebinds its object, place and person -- but
# the robot says it is adapting a distant case. The robot asks to be taught only a task it has
# no case of (or `teach: ...`). The paper adapts its Fig. 4 pair (coke/can vs cup/glass, an
# hour apart) at 0.55; a command's nearest case of its task reaches about 0.72 in the shipped
# library ("pull the chair towards me" at 23:40 -> pull-book-closer).
threshold: 0.7

# A step's verb phrase must match one of the phrases below at least this well (rapidfuzz
# ratio, 0..100; one typo in a five-letter verb scores about 89). Below it, the step is
# unmapped and the robot asks again, suggesting the `suggestions` closest phrases.
min_score: 75
suggestions: 3

# Words that only link steps or soften them; dropped before matching.
skip: [please, then, now, next, first, finally, and, after that, afterwards, just, carefully]
# Words that start a noun phrase ("grasp THE can"); pronouns refer to the previous object.
determiners: [the, a, an, my, your, our, his, her, that, this, some]
pronouns: [it, them, that one, this one]
# Words after the object that belong to the verb phrase ("put the can BACK", "bring it TO ME").
particles: [back, away, down, up, over, to, into, in, "on", onto, at, from, me, there, here, out]

# What is poured, not where: "pour water" pours where the robot is.
liquids: [water, juice, milk, tea, coffee, liquid]

# Nouns the taught tasks use that the command lexicon (rules/lexicon.yaml) does not know.
# canonical kind -> phrases; `places` are targets, `objects` are things the robot handles.
objects:
  watering_can: [watering can, water can, can for watering, sprinkling can]
places:
  plant: [plant, plants, flower, flowers, flowerpot, pot plant, houseplant]
  user: [me, you, us]

# Per sub-task type (rules/taxonomy.yaml): the phrases that name it, what its noun phrase
# fills (obj: the handled object; target: STARGET), the STARGET it gets (`target`: obj,
# room_of_obj, user, origin_or_tail, tail_or_wastebasket, none; else the noun's), its atomic actions with the values
# taught cases start with (the cognitive models adapt them). `lead` inserts a sub-task
# before it when the robot is not already there (e.g. go to the user before handing over).
# Without `actions`, the taxonomy's `usual` actions are used with empty values.
subtasks:
  Find_object:
    phrases: [find, look for, locate, search for, search, spot, look at, see where]
    noun: obj
    target: room_of_obj    # the room the object is in when the world is known, else the object
    actions: [[FindLocationFromKB, ""], [FindLocationFromVision, far-field]]
  Grasp_object:
    phrases: [grasp, grab, pick up, pick, take, hold, lift, get, seize, take hold of]
    noun: obj
    target: none           # the robot is at the object (the lead moved it there)
    lead: {subtask: Move_to_location, target: obj}
    actions: [[CalculateGraspType, ""], [InvokeArmMotionPlanner, ""], [MoveArm, ""],
              [PreshapeGripper, ""], [Grasp, ""], [StowArm, ""]]
  Move_to_location:
    phrases: [go to, move to, walk to, drive to, come to, head to, approach, go back to,
              return to, come back to, go over to, go near, navigate to, move near, go]
    noun: target
    actions: [[InvokePathPlanner, ""], [Navigation, ""]]
  Pour_liquid:
    phrases: [pour, pour water, pour water on, pour on, pour into, water, give water to,
              water it, sprinkle]
    noun: target_or_current   # "pour water": where the robot is; "water the plant": the plant
    actions: [[InvokeArmMotionPlanner, ""], [Pour, ""], [CheckQuantityWater, ""]]
  Place_object:
    phrases: [put back, put down, place, place back, put, set down, return, put away,
              leave, drop off, put on, put in, set, set on, take to, carry to, bring to]
    noun: obj
    target: origin_or_tail    # "put it on the shelf": shelf; "put the can back": the can's own
                              # kind, which the robot resolves to where it last saw the can
    lead: {subtask: Move_to_location, target: self}
    actions: [[InvokeArmMotionPlanner, ""], [Release, ""], [CheckStability, ""], [StowArm, ""]]
  Handover_object:
    phrases: [bring to me, give to me, hand to me, hand over, give me, hand me, bring me,
              give, hand, pass to me, bring back to me, deliver to me, bring]
    noun: obj
    target: user
    lead: {subtask: Move_to_location, target: self}
    actions: [[IdentifyUser, ""], [HandOver, normally], [StowArm, ""]]
  Throw_object:
    phrases: [throw away, throw in, throw into, throw, discard, bin, dispose of, toss,
              throw out, chuck]
    noun: obj
    target: tail_or_wastebasket
    lead: {subtask: Move_to_location, target: self}
    actions: [[InvokeArmMotionPlanner, ""], [ThrowObject, ""], [StowArm, ""]]
  Open_door:
    phrases: [open, open the door, open door]
    noun: target
    actions: [[CheckDoorState, ""], [InvokeArmMotionPlanner, ""], [SwingDoor, open], [StowArm, ""]]
  Push_object:
    phrases: [push, shove, push away]
    noun: obj
    target: obj
    actions: [[InvokeArmMotionPlanner, ""], [PushWithArm, "0.3"], [StowArm, ""]]
  Pull_object:
    phrases: [pull, drag, pull over]
    noun: obj
    target: obj
    actions: [[InvokeArmMotionPlanner, ""], [PullWithArm, "0.3"], [StowArm, ""]]
  Clean_area:
    phrases: [vacuum, hoover, clean, sweep, clean the floor]
    noun: target_or_current
    actions: [[Vacuum, ""], [CheckCoverage, "0.9"]]
  Wait:
    phrases: [wait, pause, wait a moment, hold on]
    noun: none
    actions: [[Wait, "5"]]

# Error-recovery routes a taught case gets (docs/architecture.md): on failure of the action,
# go back to `back_to` in the same sub-task and retry at most `retries` times.
recovery:
  Navigation: {back_to: InvokePathPlanner, retries: 2}
  PreshapeGripper: {back_to: InvokeArmMotionPlanner, retries: 2}
  Grasp: {back_to: InvokeArmMotionPlanner, retries: 1}
  Pour: {back_to: InvokeArmMotionPlanner, retries: 1}

# The category a taught task gets from its first verb when the query has none; an unknown
# verb gets a new CamelCase category derived from it ("feed the cat" -> Feeding).
categories:
  water: Watering
  pour: Pouring
  feed: Feeding
  bring: Carrying
  fetch: Carrying
  throw: Throwing
  vacuum: Vacuuming
  open: OpeningDoor
  close: ClosingDoor
  guide: Guiding
  push: Pushing
  pull: Pulling
  put: PuttingAway
  find: Searching
  tidy: Tidying
  make: Making
