;;; When recovery runs out: the task model repairs the plan from what the robot sees now, and
;;; the interaction model offers what the robot could do instead (the paper's Table 3: the task
;;; model "recovers from errors by substitution", the interaction model "makes suggestions").
;;;
;;; The Robot Task Manager calls in here when a case's recovery route is exhausted (or the
;;; failed action has none). It asserts the `failure` (with the body's failure kind), the
;;; robot's state (`robot-now`), the plan as it stands (`plan-subtask`) and how far each room
;;; is (`room-distance`), all numbered by the failure's n. A repair is one or more plan changes
;;; plus a `resume` decision that says where the run goes on; the manager reports it as a
;;; `replanned` event with the plan's diff. Loaded only when repairs are on (Session(repairs=)).
;;;
;;; resume args: subtask (id) and from: start | next (the sub-task after it) | again (the failed
;;; action itself) | retry (the last planning step at or before the failed action) | action:NAME
;;; (the sub-task's first action NAME).

;;; Repairs one run may make, whatever they are: a bound, so a run always ends.
(defglobal ?*max-repairs-per-run* = 8)
;;; Attempts after a route ran out, per action, for faults that trying again may clear (a
;;; one-off fault, a slipped grasp, an obstacle to plan around).
(defglobal ?*max-retries-per-action* = 4)

;;; "a bottle of water", "the book": an object as the robot names it to the user.
(deffunction thing-phrase (?kind ?state)
  (if (or (eq ?state "") (eq ?state ?kind) (eq ?state "box"))
   then (str-cat "the " (spaced ?kind))
   else (str-cat "a " ?state " of " (spaced ?kind))))

;;; "the kitchen, the living room and the bedroom": the rooms searched for a kind.
(deffunction searched-rooms (?k)
  (bind ?rooms (create$))
  (do-for-all-facts ((?s searched)) (eq ?s:kind ?k)
    (bind ?rooms (create$ ?rooms ?s:room)))
  (bind ?n (length$ ?rooms))
  (bind ?out "")
  (loop-for-count (?i 1 ?n)
    (bind ?sep (if (= ?i 1) then "" else (if (= ?i ?n) then " and " else ", ")))
    (bind ?out (str-cat ?out ?sep "the " (spaced (nth$ ?i ?rooms)))))
  ?out)

;;; ---- where vision has looked ----------------------------------------------------------------

;;; A far-field search of a named room that found nothing: vision looked all round that room.
(defrule remember-searched-room
  (declare (salience 40))
  (failure (action "FindLocationFromVision") (value ?v&~"near-field"&~"near") (kind "not-found")
    (target ?r) (obj ?k&~""))
  (room (id ?r))
  (not (searched (kind ?k) (room ?r)))
  =>
  (assert (searched (kind ?k) (room ?r))))

;;; ---- the object is not where the world model has it -----------------------------------------

;;; Not found, or the grasp closed on nothing, or the object left the gripper: it is not where
;;; it was believed to be. Look for it again, in the nearest room not yet searched (the robot's
;;; own room first), by re-running the plan's search for it there; the plan then goes to
;;; wherever vision finds it. A miss or a loss sends the robot looking once per failing step:
;;; found again where it failed, the object is there, and looking once more would loop.
(defrule search-nearest-unsearched-room
  (declare (salience 20))
  (failure (n ?n) (kind ?fk&"not-found"|"missed"|"lost") (obj ?k&~"") (subtask-name ?sn) (count ?c)
    (repairs ?m&:(< ?m ?*max-repairs-per-run*)))
  (test (or (eq ?fk "not-found") (= ?c 1)))
  (robot-now (n ?n) (holding ""))
  (plan-subtask (n ?n) (id ?fs) (name "Find_object") (obj ?k) (pos ?p))
  (not (plan-subtask (n ?n) (name "Find_object") (obj ?k) (pos ?p0&:(< ?p0 ?p))))
  (room-distance (n ?n) (room ?r) (hops ?h))
  (not (searched (kind ?k) (room ?r)))
  (not (and (room-distance (n ?n) (room ?r2&~?r) (hops ?h2))
            (test (or (< ?h2 ?h) (and (= ?h2 ?h) (< (str-compare ?r2 ?r) 0))))
            (not (searched (kind ?k) (room ?r2)))))
  (not (repairing (n ?n)))
  =>
  (assert (repairing (n ?n)))
  (bind ?why (str-cat "the " ?k " is not where the world model has it (" ?sn "); the "
                      (spaced ?r) " is the nearest room not searched yet ("
                      (if (= ?h 0) then "the robot is in it" else (str-cat ?h " door(s) away")) ")"))
  (assert (decision (model "task") (rule "search-nearest-unsearched-room") (kind "set-target")
    (change (str-cat "sub-task " ?fs " Find_object: look for the " ?k " in the " (spaced ?r)))
    (why ?why) (args "subtask" (str-cat ?fs) "target" ?r) (key ?n) (priority 20)))
  (assert (decision (model "task") (rule "search-nearest-unsearched-room") (kind "resume")
    (change (str-cat "search the " (spaced ?r) " for the " ?k)) (why ?why)
    (args "subtask" (str-cat ?fs) "from" "action:FindLocationFromVision") (key ?n) (priority 20))))

;;; Searched every room and found none: offer the kind most like it that the house has
;;; (cases/features.yaml's Object table), used only on a yes.
(defrule offer-similar-object-when-none-found
  (declare (salience 20))
  (failure (n ?n) (kind "not-found") (obj ?k&~"") (repairs ?m&:(< ?m ?*max-repairs-per-run*)))
  (robot-now (n ?n) (holding ""))
  (plan-subtask (n ?n) (id ?fs) (name "Find_object") (obj ?k) (pos ?p))
  (not (plan-subtask (n ?n) (name "Find_object") (obj ?k) (pos ?p0&:(< ?p0 ?p))))
  (not (and (room (id ?r)) (not (searched (kind ?k) (room ?r)))))
  (similar-kind (kind ?k) (other ?alt) (distance ?d))
  (thing (kind ?alt) (state ?s) (room ?ar&~"") (held FALSE))
  (not (question (topic "substitute") (obj ?k) (offered ?alt)))
  (not (and (similar-kind (kind ?k) (other ?alt2&~?alt) (distance ?d2))
            (test (or (< ?d2 ?d) (and (= ?d2 ?d) (< (str-compare ?alt2 ?alt) 0))))
            (thing (kind ?alt2) (room ~"") (held FALSE))
            (not (question (topic "substitute") (obj ?k) (offered ?alt2)))))
  (not (repairing (n ?n)))
  =>
  (assert (repairing (n ?n)))
  (bind ?id (str-cat "substitute:" ?k ":" ?alt))
  (bind ?text (str-cat "I looked in " (searched-rooms ?k) " and found no " (spaced ?k) ". There is "
                       (thing-phrase ?alt ?s) " in the " (spaced ?ar) "; would that do instead?"))
  ;; offered: the kind offered; alternative: its state; subtask: the plan's search for it
  (assert (question (id ?id) (topic "substitute") (text ?text) (obj ?k) (offered ?alt)
    (alternative ?s) (subtask ?fs) (options "yes" "no")))
  (assert (decision (model "interaction") (rule "offer-similar-object-when-none-found") (kind "ask")
    (change ?text)
    (why (str-cat "no " ?k " in any room; " ?alt " is the most similar kind in the house (distance "
                  ?d ")"))
    (args "id" ?id "topic" "substitute") (options "yes" "no") (key ?n) (priority 20))))

(defrule use-similar-object-when-accepted
  (answer (question ?id) (topic "substitute") (polarity "yes"))
  (question (id ?id) (obj ?k) (offered ?alt) (alternative ?s) (subtask ?fs))
  (thing (kind ?alt) (state ?s) (room ?r&~"") (held FALSE))
  (not (decision (rule "use-similar-object-when-accepted") (key ?id)))
  =>
  (bind ?why (str-cat "there is no " ?k " in the house; you accept the " ?alt))
  (assert (decision (model "task") (rule "use-similar-object-when-accepted") (kind "set-object")
    (change (str-cat ?k " -> " ?alt "/" ?s)) (why ?why) (args "obj" ?alt "state" ?s) (key ?id)))
  (assert (decision (model "task") (rule "use-similar-object-when-accepted") (kind "set-target")
    (change (str-cat "sub-task " ?fs " Find_object: look for the " ?alt " in the " (spaced ?r)))
    (why ?why) (args "subtask" (str-cat ?fs) "target" ?r) (key ?id)))
  (assert (decision (model "task") (rule "use-similar-object-when-accepted") (kind "resume")
    (change (str-cat "fetch the " ?alt " instead of the " ?k)) (why ?why)
    (args "subtask" (str-cat ?fs) "from" "start") (key ?id))))

(defrule stop-when-similar-object-declined
  (answer (question ?id) (topic "substitute") (polarity "no"))
  (question (id ?id) (obj ?k) (offered ?alt))
  (not (decision (rule "stop-when-similar-object-declined") (key ?id)))
  =>
  (assert (decision (model "interaction") (rule "stop-when-similar-object-declined") (kind "give-up")
    (change (str-cat "I looked in " (searched-rooms ?k) " and found no " ?k
                     "; you did not want the " ?alt ", so I stopped"))
    (key ?id))))

;;; Searched every room, and nothing like it to offer: say where the robot looked and stop.
(defrule stop-when-object-is-nowhere
  (declare (salience 15))
  (failure (n ?n) (kind "not-found") (obj ?k&~""))
  (robot-now (n ?n) (holding ""))
  (plan-subtask (n ?n) (name "Find_object") (obj ?k))
  (not (and (room (id ?r)) (not (searched (kind ?k) (room ?r)))))
  (not (repairing (n ?n)))
  =>
  (assert (repairing (n ?n)))
  (assert (decision (model "task") (rule "stop-when-object-is-nowhere") (kind "give-up")
    (change (str-cat "I looked in " (searched-rooms ?k) " and found no " ?k
                     ", and I know of nothing like it in the house"))
    (key ?n) (priority 15))))

;;; ---- the grasp slipped ------------------------------------------------------------------------

;;; The object slid out while lifting: open, plan the arm again to where the object is now
;;; (a slip moves it) and grasp again, a bounded number of times.
(defrule regrasp-after-slip
  (declare (salience 20))
  (failure (n ?n) (kind "slipped") (subtask ?st) (subtask-name ?sn) (obj ?k) (action ?a)
    (count ?c&:(<= ?c ?*max-retries-per-action*)) (repairs ?m&:(< ?m ?*max-repairs-per-run*)))
  (not (repairing (n ?n)))
  =>
  (assert (repairing (n ?n)))
  (assert (decision (model "task") (rule "regrasp-after-slip") (kind "resume")
    (change (str-cat "grasp the " ?k " again from a re-planned approach (" ?c "/"
                     ?*max-retries-per-action* ")"))
    (why (str-cat ?a " slipped; a slip moves the object, so the arm is planned again to where it is now"))
    (args "subtask" (str-cat ?st) "from" "action:InvokeArmMotionPlanner") (key ?n) (priority 20))))

;;; ---- a one-off fault, an obstacle on the path -------------------------------------------------

;;; The fault left nothing changed (the action did not run), so the same action again; going
;;; back to a planning step would redo what is done (a door already closed, a book pushed).
(defrule retry-after-transient-fault
  (declare (salience 20))
  (failure (n ?n) (kind "transient") (subtask ?st) (action ?a) (reason ?r)
    (count ?c&:(<= ?c ?*max-retries-per-action*)) (repairs ?m&:(< ?m ?*max-repairs-per-run*)))
  (not (repairing (n ?n)))
  =>
  (assert (repairing (n ?n)))
  (assert (decision (model "task") (rule "retry-after-transient-fault") (kind "resume")
    (change (str-cat "try " ?a " again (" ?c "/" ?*max-retries-per-action* ")"))
    (why (str-cat ?a " had a one-off fault (" ?r ")"))
    (args "subtask" (str-cat ?st) "from" "again") (key ?n) (priority 20))))

;;; Something stopped the base: the path planner, run again from here, sees the obstacle and
;;; plans around it, or through another door when the house has one; no way at all fails the
;;; planner (no-path), which no rule here repairs.
(defrule replan-around-blocked-path
  (declare (salience 20))
  (failure (n ?n) (kind "blocked") (subtask ?st) (action ?a) (target ?t)
    (count ?c&:(<= ?c ?*max-retries-per-action*)) (repairs ?m&:(< ?m ?*max-repairs-per-run*)))
  (not (repairing (n ?n)))
  =>
  (assert (repairing (n ?n)))
  (assert (decision (model "task") (rule "replan-around-blocked-path") (kind "resume")
    (change (str-cat "plan the way to " (spaced ?t) " again, around what blocks it"))
    (why (str-cat ?a " was blocked; the planner now sees the obstacle"))
    (args "subtask" (str-cat ?st) "from" "retry") (key ?n) (priority 20))))

;;; ---- the plan no longer fits ------------------------------------------------------------------

;;; A grasp step failed but the robot holds the plan's object already: go on from the next
;;; sub-task rather than grasp again.
(defrule continue-when-object-already-held
  (declare (salience 25))
  (failure (n ?n) (subtask ?st) (subtask-name "Grasp_object") (obj ?k&~"")
    (repairs ?m&:(< ?m ?*max-repairs-per-run*)))
  (robot-now (n ?n) (holding ~"") (holding-kind ?k))
  (not (repairing (n ?n)))
  =>
  (assert (repairing (n ?n)))
  (assert (decision (model "task") (rule "continue-when-object-already-held") (kind "resume")
    (change (str-cat "the " ?k " is in the gripper: go on after sub-task " ?st))
    (why "the plan grasps what the robot already holds")
    (args "subtask" (str-cat ?st) "from" "next") (key ?n) (priority 25))))

;;; ---- a door on the way is stuck ----------------------------------------------------------------

;;; The door to where the object is will not open, but the house has the same kind, or one
;;; alike, in a room the robot and the recipient reach without that door: offer it (the
;;; interaction model's suggestion; used only on a yes).
(defrule offer-object-elsewhere-when-door-stuck
  (declare (salience 20))
  (failure (n ?n) (kind "stuck") (subtask ?st) (subtask-name "Open_door") (target ?dt) (obj ?k&~"")
    (repairs ?m&:(< ?m ?*max-repairs-per-run*)))
  (robot-now (n ?n) (holding ""))
  (plan-subtask (n ?n) (id ?fs) (name "Find_object") (obj ?k) (pos ?p))
  (not (plan-subtask (n ?n) (name "Find_object") (obj ?k) (pos ?p0&:(< ?p0 ?p))))
  (thing (kind ?k) (room ?or))
  (not (reachable-without (n ?n) (door ?dt) (room ?or)))
  (recipient (id ?rid))
  (person (id ?rid) (room ?ur))
  (reachable-without (n ?n) (door ?dt) (room ?ur))
  (thing (kind ?alt) (state ?s) (room ?r) (held FALSE))
  (reachable-without (n ?n) (door ?dt) (room ?r))
  (test (or (eq ?alt ?k) (any-factp ((?x similar-kind)) (and (eq ?x:kind ?k) (eq ?x:other ?alt)))))
  (query (category ?cat))
  (not (question (topic "elsewhere") (obj ?k) (offered ?alt)))
  (not (repairing (n ?n)))
  =>
  (assert (repairing (n ?n)))
  (bind ?door (spaced (sub-string 6 (str-length ?dt) ?dt)))   ; "door:kitchen" -> "kitchen door"
  (bind ?door (if (str-index "door" ?door) then ?door else (str-cat ?door " door")))
  (bind ?id (str-cat "elsewhere:" ?k ":" ?alt ":" ?r))
  (bind ?what (thing-phrase ?alt ?s))
  (bind ?text (str-cat "The " ?door " is stuck. Shall I " (if (eq ?cat "Carrying") then "bring" else "use")
                       " " ?what " from the " (spaced ?r) " instead?"))
  ;; offered: the kind offered; alternative: its state; action: its room; subtask: the search
  (assert (question (id ?id) (topic "elsewhere") (text ?text) (obj ?k) (offered ?alt)
    (alternative ?s) (action ?r) (subtask ?fs) (options "yes" "no")))
  (assert (decision (model "interaction") (rule "offer-object-elsewhere-when-door-stuck") (kind "ask")
    (change ?text)
    (why (str-cat "the " ?door " is stuck between the robot and the " ?k "; the " (spaced ?r)
                  " has " ?what " and both the robot and the recipient reach it without that door"))
    (args "id" ?id "topic" "elsewhere") (options "yes" "no") (key ?n) (priority 20)))
  (assert (stuck-door (n ?n) (subtask ?st))))

(defrule use-object-elsewhere-when-accepted
  (answer (question ?id) (topic "elsewhere") (polarity "yes"))
  (question (id ?id) (obj ?k) (offered ?alt) (alternative ?s) (action ?r) (subtask ?fs))
  (failure (n ?n) (subtask ?st) (kind "stuck"))
  (stuck-door (n ?n) (subtask ?st))
  (not (decision (rule "use-object-elsewhere-when-accepted") (key ?id)))
  =>
  (bind ?why (str-cat "the door to the " ?k " is stuck; you accept the " ?alt " from the " (spaced ?r)))
  (assert (decision (model "task") (rule "use-object-elsewhere-when-accepted") (kind "remove-subtask")
    (change (str-cat "drop sub-task " ?st " Open_door")) (why ?why) (args "subtask" (str-cat ?st))
    (key ?id)))
  (if (neq ?alt ?k) then
    (assert (decision (model "task") (rule "use-object-elsewhere-when-accepted") (kind "set-object")
      (change (str-cat ?k " -> " ?alt "/" ?s)) (why ?why) (args "obj" ?alt "state" ?s) (key ?id))))
  (assert (decision (model "task") (rule "use-object-elsewhere-when-accepted") (kind "set-target")
    (change (str-cat "sub-task " ?fs " Find_object: look for the " ?alt " in the " (spaced ?r)))
    (why ?why) (args "subtask" (str-cat ?fs) "target" ?r) (key ?id)))
  (assert (decision (model "task") (rule "use-object-elsewhere-when-accepted") (kind "resume")
    (change (str-cat "fetch the " ?alt " from the " (spaced ?r))) (why ?why)
    (args "subtask" (str-cat ?fs) "from" "start") (key ?id))))

(defrule stop-when-object-elsewhere-declined
  (answer (question ?id) (topic "elsewhere") (polarity "no"))
  (question (id ?id) (obj ?k) (offered ?alt) (action ?r))
  (not (decision (rule "stop-when-object-elsewhere-declined") (key ?id)))
  =>
  (assert (decision (model "interaction") (rule "stop-when-object-elsewhere-declined") (kind "give-up")
    (change (str-cat "the door to the " ?k " is stuck and you did not want the " ?alt " from the "
                     (spaced ?r) ", so I stopped"))
    (key ?id))))

;;; The way to a room failed, but the robot is in that room already (a search or a repair
;;; brought it there): the move is done; go on with the next sub-task.
(defrule continue-when-already-in-target-room
  (declare (salience 25))
  (failure (n ?n) (subtask ?st) (subtask-name "Move_to_location") (target ?r) (kind "no-path"|"blocked")
    (repairs ?m&:(< ?m ?*max-repairs-per-run*)))
  (robot-now (n ?n) (room ?r))
  (room (id ?r))
  (not (repairing (n ?n)))
  =>
  (assert (repairing (n ?n)))
  (assert (decision (model "task") (rule "continue-when-already-in-target-room") (kind "resume")
    (change (str-cat "the robot is in the " (spaced ?r) " already: go on after sub-task " ?st))
    (why (str-cat "the way to the " (spaced ?r) " failed, but the move it was for is done"))
    (args "subtask" (str-cat ?st) "from" "next") (key ?n) (priority 25))))
