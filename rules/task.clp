;;; The task model (the paper's Table 3): generates the details of the task procedure and
;;; modifies the retrieved case from the command, the ongoing dialogue and what the robot
;;; learns while doing the task (its world model, its recent percepts).

;;; A location vision reported within this many seconds is fresh enough to skip Find_object.
(defglobal ?*fresh-memory-seconds* = 300)

;;; ---- the command adapts the retrieved case ----------------------------------------------------
;;; The query's object, state, place, destination and person are bound into the case before
;;; these rules run (engine/reuse/roles.py): one mechanism for every role and task category.

;;; ---- what the robot already knows: skip searching -------------------------------------------

(defrule skip-find-when-location-fresh
  (subtask (id ?id) (name "Find_object") (obj ?o&~""))
  (case (obj ?o))
  (plan-object (kind ?k&~""))
  (memory (kind ?k) (room ?r) (age ?a&:(< ?a ?*fresh-memory-seconds*)))
  ;; the world model still has one there (not carried off since vision saw it)
  (thing (kind ?k) (room ?r) (held FALSE))
  (not (decision (rule "skip-find-when-location-fresh") (key ?id)))
  =>
  (assert (decision (model "task") (rule "skip-find-when-location-fresh") (kind "remove-subtask")
    (change (str-cat "skip sub-task " ?id " Find_object (" ?k ")"))
    (why (str-cat "vision saw the " ?k " in the " (spaced ?r) " " ?a " s ago (fresh: under "
                  ?*fresh-memory-seconds* " s)"))
    (args "subtask" (str-cat ?id)) (key ?id))))

;;; ---- the route: engine/reuse/routes.py computes each Move_to_location's leg and the doors it
;;; crosses (leg, leg-door facts); the task model decides what a closed door on the way means.

;;; A closed door on the way: open it first, once, before the first leg that crosses it,
;;; and in the order the route meets the doors.
(defrule insert-open-door-for-closed-door
  (leg-door (subtask ?id) (door ?d) (hop ?h))
  (door (id ?d) (open FALSE))
  (not (leg-door (subtask ?e&:(< ?e ?id)) (door ?d)))
  (not (and (leg-door (subtask ?id) (door ?d0) (hop ?h0&:(< ?h0 ?h)))
            (door (id ?d0) (open FALSE))
            (not (decision (rule "insert-open-door-for-closed-door") (key ?d0)))))
  (not (decision (rule "insert-open-door-for-closed-door") (key ?d)))
  (leg (subtask ?id) (from ?a) (to ?b))
  =>
  (assert (decision (model "task") (rule "insert-open-door-for-closed-door") (kind "insert-subtask")
    (change (str-cat "insert Open_door door:" ?d " before sub-task " ?id))
    (why (str-cat "the door " ?d " is closed on the way from the " (spaced ?a) " to the " (spaced ?b)))
    ;; go to the door first: the robot may be anywhere on the leg when it meets it
    (args "before" (str-cat ?id) "name" "Open_door" "target" (str-cat "door:" ?d) "obj" ""
          "actions" (str-cat "InvokePathPlanner=door:" ?d ";Navigation=door:" ?d ";CheckDoorState=;"
                             "InvokeArmMotionPlanner=door:" ?d ";SwingDoor=open;StowArm="))
    (key ?d))))

;;; Doors are left as found: a door the robot opened to pass is closed again when the task is
;;; done (the robot pushes it shut from the side its panel swung to, and may stay on that
;;; side). A courtesy: when it fails the robot says why and the task stands. A door the task
;;; itself is about is not opened by the rule above, so it is left as the task made it.
(defrule close-door-opened-to-pass
  (decision (rule "insert-open-door-for-closed-door") (key ?d))
  (not (decision (rule "close-door-opened-to-pass") (key ?d)))
  =>
  (assert (decision (model "task") (rule "close-door-opened-to-pass") (kind "insert-subtask")
    (priority -10)  ; shown and applied after the doors to open
    (change (str-cat "insert Open_door door:" ?d " (SwingDoor=close) at the end"))
    (why (str-cat "the door " ?d " was closed: I opened it to pass, and leave it as I found it"))
    (args "at" "end" "courtesy" "TRUE" "name" "Open_door" "target" (str-cat "door:" ?d) "obj" ""
          "actions" (str-cat "InvokePathPlanner=door:" ?d ";Navigation=door:" ?d ";CheckDoorState=;"
                             "InvokeArmMotionPlanner=door:" ?d ";SwingDoor=close;StowArm="))
    (key ?d))))

;;; ---- grasping: the grasp type follows the object's shape (Fig. 7, step 11) ---------------

(defrule shape-from-vision
  (declare (salience 50))
  (percept (found TRUE) (kind ?k) (state ?s) (shape ?sh&~""))
  =>
  (assert (known-shape (kind ?k) (state ?s) (shape ?sh) (source "vision"))))

(defrule shape-from-world-model
  (declare (salience 50))
  (thing (kind ?k) (state ?s) (shape ?sh&~""))
  =>
  (assert (known-shape (kind ?k) (state ?s) (shape ?sh) (source "world model"))))

;;; Vision overrides the world model when they disagree.
(defrule grasp-type-from-shape
  (current (subtask ?st) (name "Grasp_object"))
  (current-action (subtask ?st) (name "CalculateGraspType") (value ?v))
  (plan-object (kind ?k) (state ?s))
  (known-shape (kind ?k) (state ?s) (shape ?sh&~?v) (source ?src))
  (not (known-shape (kind ?k) (state ?s) (source "vision") (shape ~?sh)))
  (not (decision (rule "grasp-type-from-shape") (key ?st)))
  =>
  (assert (decision (model "task") (rule "grasp-type-from-shape") (kind "set-value")
    (change (str-cat "CalculateGraspType := " ?sh))
    (why (str-cat "the " ?s " of " ?k " is a " ?sh " (" ?src ")"))
    (args "subtask" (str-cat ?st) "action" "CalculateGraspType" "value" ?sh) (key ?st))))

(defrule preshape-gripper-for-grasp-type
  (current (subtask ?st) (name "Grasp_object"))
  (current-action (subtask ?st) (name "PreshapeGripper") (value ?v))
  (plan-object (kind ?k) (state ?s))
  (known-shape (kind ?k) (state ?s) (shape ?sh&~?v))
  (not (known-shape (kind ?k) (state ?s) (source "vision") (shape ~?sh)))
  (not (decision (rule "preshape-gripper-for-grasp-type") (key ?st)))
  =>
  (assert (decision (model "task") (rule "preshape-gripper-for-grasp-type") (kind "set-value")
    (change (str-cat "PreshapeGripper := " ?sh))
    (why (str-cat "pre-shape the grippers for a " ?sh " grasp"))
    (args "subtask" (str-cat ?st) "action" "PreshapeGripper" "value" ?sh) (key ?st))))

;;; A plan that names no state (a taught "find the watering can") takes the state vision sees:
;;; nothing contradicts the case, so there is nothing to ask; the grasp rules then know the shape.
(defrule adopt-perceived-state-when-plan-has-none
  (declare (salience 60))
  (percept (found TRUE) (kind ?k&~"") (state ?s&~""))
  (plan-object (kind ?k) (state ""))
  (not (decision (rule "adopt-perceived-state-when-plan-has-none")))
  =>
  (assert (decision (model "task") (rule "adopt-perceived-state-when-plan-has-none")
    (kind "set-object") (change (str-cat ?k " -> " ?k "/" ?s))
    (why (str-cat "vision found the " ?k " as a " ?s "; the plan named no state"))
    (args "obj" ?k "state" ?s) (priority 60))))

;;; ---- the dialogue resolves an ambiguity (Fig. 7, step 7) --------------------------------------

(defrule accept-perceived-state
  (answer (question ?id) (topic "object-state") (polarity "yes"))
  (question (id ?id) (obj ?k) (offered ?s) (alternative ?p))
  (not (decision (rule "accept-perceived-state") (key ?id)))
  =>
  (assert (decision (model "task") (rule "accept-perceived-state") (kind "set-object")
    (change (str-cat ?k "/" ?p " -> " ?k "/" ?s))
    (why (str-cat "you accept a " ?s " of " ?k " instead of a " ?p))
    (args "obj" ?k "state" ?s) (key ?id))))

(defrule keep-case-state-when-user-declines
  (answer (question ?id) (topic "object-state") (polarity "no") (value ?v))
  (question (id ?id) (obj ?k) (offered ?s) (alternative ?p))
  (not (decision (rule "keep-case-state-when-user-declines") (key ?id)))
  =>
  (bind ?want (if (and (neq ?v "") (neq ?v ?s)) then ?v else ?p))
  (assert (decision (model "task") (rule "keep-case-state-when-user-declines") (kind "set-object")
    (change (str-cat "keep " ?k "/" ?want))
    (why (str-cat "you do not want a " ?s " of " ?k "; look for a " ?want))
    (args "obj" ?k "state" ?want) (key ?id))))

;;; Declined, and the house has no such object (the world model knows none, and vision found
;;; only the one offered): say so and stop safely rather than bring what the user declined.
(defrule stop-when-declined-object-is-nowhere
  (declare (salience 5))
  (decision (rule "keep-case-state-when-user-declines") (key ?id) (args "obj" ?k "state" ?want))
  (question (id ?id) (offered ?s&~?want))
  (not (thing (kind ?k) (state ?want)))
  (not (decision (rule "stop-when-declined-object-is-nowhere") (key ?id)))
  =>
  (assert (decision (model "task") (rule "stop-when-declined-object-is-nowhere") (kind "refuse")
    (change (str-cat "you did not want the " ?s " of " ?k ", and there is no " ?want " of " ?k
                     " in the house that I know of, so I stopped"))
    (why (str-cat "you declined the " ?s "; the world model has no " ?k " as a " ?want))
    (key ?id))))

(defrule set-object-from-choice
  (answer (question ?id) (topic "which-state") (value ?v&~""))
  (question (id ?id) (obj ?k) (options $?opts))
  (test (member$ ?v ?opts))
  (not (decision (rule "set-object-from-choice") (key ?id)))
  =>
  (assert (decision (model "task") (rule "set-object-from-choice") (kind "set-object")
    (change (str-cat ?k " -> " ?k "/" ?v))
    (why (str-cat "you chose the " ?v " of " ?k))
    (args "obj" ?k "state" ?v) (key ?id))))

(defrule set-object-from-named-object
  (answer (question ?id) (topic "which-object") (value ?v&~""))
  (question (id ?id))
  (query (state ?s))
  (not (decision (rule "set-object-from-named-object") (key ?id)))
  =>
  (assert (decision (model "task") (rule "set-object-from-named-object") (kind "set-object")
    (change (str-cat "object := " ?v))
    (why (str-cat "the command did not say what; you named the " ?v))
    (args "obj" ?v "state" ?s) (key ?id))))
