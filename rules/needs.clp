;;; The needs model (the paper's Table 3): conditions that bound the robot's behaviour but
;;; are not in the task model: common sense, safety, and the robot's own limits, which it
;;; knows by introspecting its capabilities (rules/robot.yaml: IDRO has two grippers, no
;;; multi-fingered hand, a payload limit, a fixed set of effectors).

;;; Vacuuming is noisy from this hour until that one (minutes after midnight: 22:00-07:00).
(defglobal ?*late-from* = 1320 ?*late-until* = 420)

;;; The effector each sub-task type needs (capability "effector" in rules/robot.yaml).
(deftemplate subtask-needs (slot subtask) (slot effector))
(deffacts subtask-effectors
  (subtask-needs (subtask "Move_to_location") (effector "navigate"))
  (subtask-needs (subtask "Grasp_object") (effector "grasp"))
  (subtask-needs (subtask "Throw_object") (effector "throw"))
  (subtask-needs (subtask "Open_door") (effector "open-door"))
  (subtask-needs (subtask "Handover_object") (effector "handover"))
  (subtask-needs (subtask "Push_object") (effector "push"))
  (subtask-needs (subtask "Pull_object") (effector "pull"))
  (subtask-needs (subtask "Clean_area") (effector "vacuum"))
  (subtask-needs (subtask "Pour_liquid") (effector "pour"))
  (subtask-needs (subtask "Place_object") (effector "grasp")))

;;; ---- the robot's own limits ------------------------------------------------------------------

(defrule refuse-missing-effector
  (declare (salience 30))
  (subtask (id ?id) (name ?n))
  (subtask-needs (subtask ?n) (effector ?e))
  (not (capability (name "effector") (value ?e)))
  (not (decision (rule "refuse-missing-effector")))
  =>
  (assert (decision (model "needs") (rule "refuse-missing-effector") (kind "refuse")
    (change (str-cat "I cannot do this: sub-task " ?id " " ?n " needs to " ?e
                     ", and I have no effector for that."))
    (key ?e) (priority 30))))

;;; The push limit (rules/robot.yaml push_kg), -1 when the body states none.
(deffunction push-limit ()
  (bind ?f (find-fact ((?l limit)) (eq ?l:name "push-kg")))
  (if (> (length$ ?f) 0) then (fact-slot-value (nth$ 1 ?f) value) else -1))

;;; Only objects the plan lifts count: the case grasps them. A pull of what the robot can push
;;; instead is adapted, not refused (push-from-the-far-side-what-the-gripper-cannot-hold).
(defrule refuse-over-payload
  (declare (salience 30))
  (subtask (name "Grasp_object"))
  (plan-object (kind ?k&~""))
  (limit (name "payload-kg") (value ?max))
  (thing (kind ?k) (mass ?m&:(> ?m ?max)))
  (not (thing (kind ?k) (mass ?m2&:(<= ?m2 ?max))))
  (not (decision (rule "refuse-over-payload")))
  (not (decision (rule "push-from-the-far-side-what-the-gripper-cannot-hold")))
  (case (category ?c))
  =>
  (bind ?how (if (eq ?c "Pulling") then (str-cat "pull the " (spaced ?k) " (my gripper must hold it to pull)")
              else (str-cat "lift the " (spaced ?k))))
  (bind ?push (push-limit))
  (bind ?nor (if (and (eq ?c "Pulling") (>= ?push 0) (> ?m ?push))
              then (str-cat ", and I can push at most " ?push " kg") else ""))
  (assert (decision (model "needs") (rule "refuse-over-payload") (kind "refuse")
    (change (str-cat "I cannot " ?how ": it weighs " ?m " kg and I can hold at most "
                     ?max " kg" ?nor "."))
    (key ?k) (priority 30))))

;;; What the arm cannot slide (over push-kg, rules/robot.yaml) is not pushed: any plan that
;;; pushes it (a push, or a pull kept as a push from the far side) is refused before it moves.
(defrule refuse-over-push-limit
  (declare (salience 30))
  (action (name "PushWithArm"))
  (plan-object (kind ?k&~""))
  (limit (name "push-kg") (value ?max))
  (thing (kind ?k) (mass ?m&:(> ?m ?max)))
  (not (thing (kind ?k) (mass ?m2&:(<= ?m2 ?max))))
  (not (decision (rule "refuse-over-push-limit")))
  =>
  (assert (decision (model "needs") (rule "refuse-over-push-limit") (kind "refuse")
    (change (str-cat "I cannot push the " (spaced ?k) ": it weighs " ?m " kg and I can push at most "
                     ?max " kg."))
    (key ?k) (priority 30))))

;;; The body says which things its gripper cannot open around (too wide): a plan that grasps
;;; one is refused before the robot drives there, as an object too heavy is.
(defrule refuse-too-wide-for-the-gripper
  (declare (salience 30))
  (subtask (name "Grasp_object"))
  (plan-object (kind ?k&~""))
  (thing (kind ?k) (fits-gripper FALSE) (width ?w))
  (not (thing (kind ?k) (fits-gripper TRUE)))
  (not (decision (rule "refuse-too-wide-for-the-gripper")))
  (not (decision (rule "push-from-the-far-side-what-the-gripper-cannot-hold")))
  =>
  (assert (decision (model "needs") (rule "refuse-too-wide-for-the-gripper") (kind "refuse")
    (change (str-cat "I cannot take the " (spaced ?k) ": it is " (integer (round (* 100 ?w)))
                     " cm across, wider than my gripper opens."))
    (key ?k) (priority 30))))

;;; A pull needs the object in the gripper; what the gripper cannot hold (over the payload, or
;;; too wide) but the robot can push comes to the person all the same: the robot stands on the
;;; object's far side from them and pushes it toward them as far as the pull would have
;;; brought it (the body stops short of the person). The person is the pull's recipient: the
;;; speaker ("user"), or the household member the command names.
(defrule push-from-the-far-side-what-the-gripper-cannot-hold
  (declare (salience 35))   ; before the refusals of what the gripper cannot hold
  (subtask (id ?g) (name "Grasp_object"))
  (subtask (id ?p&:(> ?p ?g)) (name "Pull_object"))
  (action (subtask ?p) (name "PullWithArm") (value ?d))
  (subtask (id ?mv&:(< ?mv ?g)) (name "Move_to_location") (target ?k))
  (plan-object (kind ?k&~""))
  (limit (name "payload-kg") (value ?max))
  (thing (kind ?k) (mass ?m) (width ?w) (fits-gripper ?fits))
  (test (or (> ?m ?max) (eq ?fits FALSE)))
  (not (thing (kind ?k) (mass ?m2&:(<= ?m2 ?max)) (fits-gripper TRUE)))
  (capability (name "effector") (value "push"))
  (limit (name "push-kg") (value ?push&:(<= ?m ?push)))
  (recipient (id ?r))
  (context (user ?u))
  (not (decision (rule "push-from-the-far-side-what-the-gripper-cannot-hold")))
  =>
  (bind ?to (if (eq ?r ?u) then "user" else ?r))
  (bind ?you (if (eq ?r ?u) then "you" else (str-cat "the " (spaced ?r))))
  (bind ?it (str-cat "The " (spaced ?k)))
  (bind ?why (if (> ?m ?max)
              then (str-cat "it weighs " ?m " kg and my gripper holds at most " ?max " kg")
              else (str-cat "it is " (integer (round (* 100 ?w))) " cm across, wider than my gripper opens")))
  (bind ?rule "push-from-the-far-side-what-the-gripper-cannot-hold")
  (assert (decision (model "needs") (rule ?rule) (kind "remove-subtask") (priority 35)
    (change (str-cat ?it " is too " (if (> ?m ?max) then "heavy" else "wide") " for my gripper: I will push it toward "
                     ?you " from its far side"))
    (why (str-cat ?why "; I can push up to " ?push " kg"))
    (args "subtask" (str-cat ?g)) (key ?g)))
  (assert (decision (model "needs") (rule ?rule) (kind "set-target") (priority 35)
    (change (str-cat "go to the far side of the " (spaced ?k) " from " ?you))
    (why "standing there, a push sends it toward them")
    (args "subtask" (str-cat ?mv) "target" (str-cat "far-side:" ?to)) (key ?mv)))
  (assert (decision (model "needs") (rule ?rule) (kind "substitute") (priority 35)
    (change (str-cat "push the " (spaced ?k) " " ?d " m toward " ?you " instead of pulling it"))
    (why "the distance the pull would have brought it, stopping short of them")
    (args "subtask" (str-cat ?p) "actions" (str-cat "PushWithArm=" ?d ";CheckStability=;StowArm="))
    (key ?p)))
  (assert (decision (model "needs") (rule ?rule) (kind "set-target") (priority 35)
    (change (str-cat "the " (spaced ?k) " comes to " ?you))
    (why "a push toward a person stops short of them")
    (args "subtask" (str-cat ?p) "target" ?to) (key ?p "to"))))

;;; The other way round: a pull kept as a push from the far side (a case retained after the rule
;;; above, reused for another object) of what the gripper can hold is a pull in the gripper again:
;;; a generic grasp before the pull (the grasp rules type it by the object's shape), the drive to
;;; the object itself, and the pull's own actions.
(defrule pull-in-the-gripper-what-it-can-hold
  (declare (salience 35))
  (subtask (id ?mv) (name "Move_to_location") (target ?far&:(eq (str-index "far-side:" ?far) 1)))
  (subtask (id ?p&:(> ?p ?mv)) (name "Pull_object"))
  (action (subtask ?p) (name "PushWithArm") (value ?d))
  (not (subtask (name "Grasp_object")))
  (plan-object (kind ?k&~""))
  (limit (name "payload-kg") (value ?max))
  (thing (kind ?k) (mass ?m&:(<= ?m ?max)) (fits-gripper TRUE))
  (capability (name "effector") (value "grasp"))
  (not (decision (rule "pull-in-the-gripper-what-it-can-hold")))
  =>
  (bind ?rule "pull-in-the-gripper-what-it-can-hold")
  (assert (decision (model "needs") (rule ?rule) (kind "insert-subtask") (priority 35)
    (change (str-cat "The " (spaced ?k) " fits my gripper: I will take hold of it and pull it"))
    (why (str-cat "it weighs " ?m " kg, within my " ?max " kg; the case pushed a thing I could not hold"))
    (args "before" (str-cat ?p) "name" "Grasp_object" "target" "" "obj" ?k
          "actions" (str-cat "CalculateGraspType=;InvokeArmMotionPlanner=" ?k ";MoveArm=" ?k
                             ";PreshapeGripper=;Grasp=" ?k ";StowArm="))
    (key ?p "grasp")))
  (assert (decision (model "needs") (rule ?rule) (kind "set-target") (priority 35)
    (change (str-cat "go to the " (spaced ?k) " itself")) (why "a pull takes it from the near side")
    (args "subtask" (str-cat ?mv) "target" ?k) (key ?mv)))
  (assert (decision (model "needs") (rule ?rule) (kind "substitute") (priority 35)
    (change (str-cat "pull the " (spaced ?k) " " ?d " m instead of pushing it"))
    (why "held in the gripper, it comes as far as the push would have sent it")
    (args "subtask" (str-cat ?p) "actions" (str-cat "PullWithArm=" ?d ";Release=;CheckStability=;StowArm="))
    (key ?p)))
  (assert (decision (model "needs") (rule ?rule) (kind "set-target") (priority 35)
    (change "the pull brings it toward me") (why "a pull in the gripper needs no person to push toward")
    (args "subtask" (str-cat ?p) "target" "") (key ?p "to"))))

;;; The robot could not get to the object's far side from the person (the body found no free
;;; spot there, or no way to one: its failure kind "no-path" on the way to "far-side:PERSON"):
;;; it can neither hold the object nor push it toward them, so it says so and stops, instead of
;;; asking to try again.
(defrule refuse-pull-when-the-far-side-is-out-of-reach
  (declare (salience 30))
  (failure (n ?n) (subtask-name "Move_to_location") (kind "no-path")
    (target ?t&:(eq (str-index "far-side:" ?t) 1)))
  (plan-object (kind ?k))   ; what the gripper holds is pulled, not pushed (the rule above)
  (not (decision (rule "refuse-pull-when-the-far-side-is-out-of-reach")))
  =>
  (assert (repairing (n ?n)))
  (bind ?to (sub-string 10 (str-length ?t) ?t))
  (bind ?you (if (eq ?to "user") then "you" else (str-cat "the " (spaced ?to))))
  (assert (decision (model "needs") (rule "refuse-pull-when-the-far-side-is-out-of-reach") (kind "refuse")
    (change (str-cat "I cannot bring the " (spaced ?k) " to " ?you ": my gripper cannot hold it, and "
                     "I cannot get to its far side to push it toward " ?you " from there."))
    (key ?n) (priority 30))))

;;; What this body cannot do at all (its failure kind "unsupported", engine/robot.py: a thing on
;;; a top above what the camera sees or the arm reaches, a door that stands where no spot lets
;;; the arm swing it): trying again changes nothing, so the robot says why and stops.
(defrule refuse-what-the-body-cannot-do
  (declare (salience 30))
  (failure (n ?n) (kind "unsupported") (reason ?r))
  (not (decision (rule "refuse-what-the-body-cannot-do")))
  =>
  (assert (repairing (n ?n)))
  (assert (decision (model "needs") (rule "refuse-what-the-body-cannot-do") (kind "refuse")
    (change (str-cat "I cannot do that: " ?r "."))
    (key ?n) (priority 30))))

;;; Introspect capability (Fig. 7, step 12): a generic Grasp needs a multi-fingered hand;
;;; IDRO's two grippers perform a grasp typed by the object's shape.
(defrule typed-grasp-for-two-grippers
  (current (subtask ?st) (name "Grasp_object"))
  (current-action (subtask ?st) (name "Grasp"))
  (not (capability (name "multi-fingered-hand") (value "yes")))
  (plan-object (kind ?k) (state ?s))
  (known-shape (kind ?k) (state ?s) (shape ?sh))
  (not (known-shape (kind ?k) (state ?s) (source "vision") (shape ~?sh)))
  (grasp-type (shape ?sh) (action ?typed))
  (limit (name "grippers") (value ?g))
  (not (decision (rule "typed-grasp-for-two-grippers") (key ?st)))
  =>
  (assert (decision (model "needs") (rule "typed-grasp-for-two-grippers") (kind "replace-action")
    (change (str-cat "Grasp -> " ?typed))
    (why (str-cat "IDRO has only " ?g " grippers, no multi-fingered hand: a " ?sh
                  " is grasped with " ?typed))
    (args "subtask" (str-cat ?st) "action" "Grasp" "name" ?typed) (key ?st))))

(defrule refuse-unsupported-grasp-type
  (declare (salience 30))
  (current (subtask ?st) (name "Grasp_object"))
  (not (capability (name "multi-fingered-hand") (value "yes")))
  (plan-object (kind ?k) (state ?s))
  (known-shape (kind ?k) (state ?s) (shape ?sh))
  (not (known-shape (kind ?k) (state ?s) (source "vision") (shape ~?sh)))
  (not (grasp-type (shape ?sh)))
  (not (decision (rule "refuse-unsupported-grasp-type") (key ?st)))
  =>
  (assert (decision (model "needs") (rule "refuse-unsupported-grasp-type") (kind "refuse")
    (change (str-cat "I cannot grasp the " ?k ": my grippers hold no " ?sh "-shaped object."))
    (key ?st) (priority 30))))

;;; ---- safety and common sense -----------------------------------------------------------------

(defrule refuse-hot-drink-for-child
  (declare (salience 30))
  (subtask (name "Handover_object"))
  (plan-object (kind ?k&~""))
  (thing (kind ?k) (hot TRUE))
  (not (thing (kind ?k) (hot FALSE)))
  (recipient (id ?u))
  (age-group (user ?u) (group "child"))
  (not (decision (rule "refuse-hot-drink-for-child")))
  =>
  (assert (decision (model "needs") (rule "refuse-hot-drink-for-child") (kind "refuse")
    (change (str-cat "I will not hand a hot " ?k " to a child; please ask an adult."))
    (key ?k) (priority 30))))

;;; The room is the Clean_area sub-task's (the command's room, bound into the case): the user
;;; model remembers a yes per room (rules/user.clp learn-consent-to-vacuum-late) and then says
;;; so instead of asking (vacuum-late-with-standing-consent, which fires first).
(deffunction is-late (?m) (and (>= ?m 0) (or (>= ?m ?*late-from*) (< ?m ?*late-until*))))

(defrule ask-before-vacuuming-late
  (declare (salience 10))
  (query (category "Vacuuming"))
  (context (time ?t) (minutes ?m&:(is-late ?m)))
  (subtask (name "Clean_area") (target ?room))
  (not (decision (rule "ask-before-vacuuming-late")))
  (not (decision (rule "vacuum-late-with-standing-consent")))
  =>
  (bind ?text (str-cat "It is late (" ?t "); vacuuming is noisy. Vacuum anyway?"))
  (assert (question (id "late-night") (topic "late-night") (text ?text) (obj ?room)
    (options "yes" "no")))
  (assert (decision (model "needs") (rule "ask-before-vacuuming-late") (kind "ask")
    (change ?text) (why "vacuuming between 22:00 and 07:00 wakes the household")
    (args "id" "late-night" "topic" "late-night") (options "yes" "no") (priority 10))))

(defrule stop-vacuuming-when-user-declines
  (answer (question ?id) (topic "late-night") (polarity "no"))
  (question (id ?id))
  (not (decision (rule "stop-vacuuming-when-user-declines")))
  =>
  (assert (decision (model "needs") (rule "stop-vacuuming-when-user-declines") (kind "refuse")
    (change "you decided not to vacuum at night"))))

;;; Common sense: a door already as the command wants it needs no trip ("open the kitchen
;;; door" when it is open). The door is the one the command names: a door named by its own id is
;;; the destination ("door:serving_door", whatever room the Target is); else the Target's id, else
;;; the only door of that room.
(defrule refuse-door-already-as-asked
  (declare (salience 40))
  (query (category ?c&"OpeningDoor"|"ClosingDoor") (target ?t&~"") (destination ?dest))
  (door (id ?d) (room-a ?a) (room-b ?b) (open ?open))
  (test (if (eq (str-index "door:" ?dest) 1) then (eq ?dest (str-cat "door:" ?d))
          else (or (eq ?d ?t) (and (or (eq ?a ?t) (eq ?b ?t))
                     (not (any-factp ((?o door)) (and (neq ?o:id ?d) (or (eq ?o:room-a ?t) (eq ?o:room-b ?t)))))))))
  (test (eq ?open (if (eq ?c "OpeningDoor") then TRUE else FALSE)))
  (not (decision (rule "refuse-door-already-as-asked")))
  =>
  (bind ?state (if (eq ?c "OpeningDoor") then "open" else "closed"))
  (assert (decision (model "needs") (rule "refuse-door-already-as-asked") (kind "refuse")
    (change (str-cat "the " ?d " door is already " ?state ": there is nothing to do"))
    (why (str-cat "the world model has the " ?d " door " ?state)) (priority 40))))

;;; Guiding someone to the room they are in: say so rather than walk them round. The guided
;;; person is the one the command names, else the speaker (where the context says they are).
(defrule refuse-guiding-to-where-the-person-is
  (declare (salience 40))
  (query (category "Guiding") (target ?t&~"") (person ?p))
  (context (location ?here))
  (or (test (and (eq ?p "") (eq ?t ?here)))
      (person (id ?p&~"") (room ?t)))
  (not (decision (rule "refuse-guiding-to-where-the-person-is")))
  =>
  (assert (decision (model "needs") (rule "refuse-guiding-to-where-the-person-is") (kind "refuse")
    (change (if (eq ?p "") then (str-cat "you are already in the " (spaced ?t))
                else (str-cat "the " ?p " is already in the " (spaced ?t))))
    (why "the person to guide is in the room they are to be taken to") (priority 40))))
