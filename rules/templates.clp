;;; IDRO's working memory: the shared vocabulary of the four cognitive models (the paper's
;;; Table 3). engine/reuse/models.py asserts these facts with Template.assert_fact, one slot value at
;;; a time, so user text and world names are only ever string data; rules assert `decision`
;;; facts that Python reads back as engine/decisions.py values.
;;;
;;; Loaded first; task.clp, interaction.clp, needs.clp and user.clp follow, in that order.

;;; ---- the new problem: the command and its context ----------------------------------------
(deftemplate query
  (slot text (default "")) (slot category (default ""))
  (slot obj (default "")) (slot state (default "")) (slot container (default ""))
  (slot target (default "")) (slot destination (default "")) (slot person (default ""))
  (slot unnamed (default "")))   ; unknown words where the thing goes ("fizzy drink"), none named

(deftemplate context
  (slot user (default "")) (slot location (default "")) (slot time (default ""))
  (slot minutes (type INTEGER) (default -1))          ; minutes after midnight; -1: not said
  (slot noise (default "")))

;;; ---- the retrieved case (RTDL) ---------------------------------------------------------------
(deftemplate case
  (slot id (default "")) (slot category (default ""))
  (slot obj (default "")) (slot state (default "")) (slot container (default "")))

(deftemplate case-feature (slot name) (slot value (default "")))

(deftemplate subtask
  (slot id (type INTEGER)) (slot name (default ""))
  (slot target (default "")) (slot obj (default "")) (slot case-ref (default "")))

(deftemplate action
  (slot subtask (type INTEGER)) (slot id (type INTEGER))
  (slot name (default "")) (slot value (default "")))

;;; What the plan handles now: starts as the case's object and follows every set-object.
(deftemplate plan-object (slot kind (default "")) (slot state (default "")))

;;; ---- the user model's profile ----------------------------------------------------------------
(deftemplate user
  (slot id) (slot name (default "")) (slot age (type INTEGER) (default -1))   ; -1: unknown
  (slot relation (default "")) (slot manner (default "")))                     ; manner: override

;;; Who receives the handled object: the speaker, or the household member the command names
;;; ("bring grandma the cup"); the hand-over manner and the child/hot-drink limit are theirs.
(deftemplate recipient (slot id))

(deftemplate preference (slot user) (slot key) (slot value (default "")))

;;; ---- the robot's own body (rules/robot.yaml): the needs model introspects these -----------
(deftemplate capability (slot name) (slot value (default "")))               ; e.g. effector vacuum
(deftemplate limit (slot name) (slot value (type FLOAT INTEGER)))            ; e.g. payload-kg 1.5
(deftemplate grasp-type (slot shape) (slot action))                           ; cylinder GraspCylinder

;;; ---- the world model ---------------------------------------------------------------------------
(deftemplate room (slot id))
(deftemplate thing   ; a world object ("object" is reserved in CLIPS)
  (slot id) (slot kind (default "")) (slot state (default "")) (slot shape (default ""))
  (slot room (default "")) (slot mass (type FLOAT INTEGER) (default 0.0))
  (slot hot (type SYMBOL) (allowed-symbols FALSE TRUE) (default FALSE))
  (slot held (type SYMBOL) (allowed-symbols FALSE TRUE) (default FALSE))
  (slot width (type FLOAT INTEGER) (default 0.0))   ; m across where a grasp closes on it
  (slot fits-gripper (type SYMBOL) (allowed-symbols FALSE TRUE) (default TRUE)))
(deftemplate door
  (slot id) (slot room-a) (slot room-b)
  (slot open (type SYMBOL) (allowed-symbols FALSE TRUE) (default TRUE)))
(deftemplate person (slot id) (slot room))
(deftemplate robot (slot room (default "")))
;;; What vision saw lately: an object kind, the room, seconds since it was last seen.
(deftemplate memory (slot kind) (slot room) (slot age (type FLOAT INTEGER)))

;;; ---- what happens while the plan runs --------------------------------------------------------
;;; The sub-task about to run; turn counts before_subtask calls, the newest one is current.
(deftemplate current (slot subtask (type INTEGER)) (slot name (default ""))
  (slot target (default "")) (slot obj (default "")) (slot turn (type INTEGER) (default 0)))
(deftemplate current-action (slot subtask (type INTEGER)) (slot id (type INTEGER))
  (slot name (default "")) (slot value (default "")) (slot turn (type INTEGER) (default 0)))
(deftemplate percept
  (slot subtask (type INTEGER)) (slot action (default ""))
  (slot found (type SYMBOL) (allowed-symbols FALSE TRUE) (default TRUE))
  (slot object (default "")) (slot kind (default "")) (slot state (default ""))
  (slot shape (default "")) (slot room (default "")))
(deftemplate failure
  (slot subtask (type INTEGER)) (slot subtask-name (default "")) (slot action (default ""))
  (slot reason (default "")) (slot count (type INTEGER) (default 1))
  ;; n numbers the run's exhausted failures; kind is the body's FAILURE_KINDS key
  ;; (engine/robot.py); target, obj and value are the sub-task's, the plan's object and the
  ;; action's; repairs counts the repairs already made in this run
  (slot n (type INTEGER) (default 0)) (slot kind (default "")) (slot target (default ""))
  (slot obj (default "")) (slot value (default "")) (slot repairs (type INTEGER) (default 0)))

;;; When recovery ran out (failure n): the robot's state, and how far each room is from the
;;; robot (door hops, engine/reuse/routes.py).
(deftemplate robot-now (slot n (type INTEGER)) (slot room (default ""))
  (slot holding (default "")) (slot holding-kind (default "")))
;;; The plan as it stands, repairs and decisions applied: re-asserted at every hook after start
;;; (before a sub-task, a percept, an answer, a failure, the outcome) whenever it changed, the
;;; old facts retracted (forget-plan). pos counts from 0; done: the run is past that sub-task;
;;; n: the failures so far (a failure's rules join it on n).
(deftemplate plan-subtask (slot n (type INTEGER)) (slot id (type INTEGER)) (slot pos (type INTEGER))
  (slot name (default "")) (slot target (default "")) (slot obj (default ""))
  (slot done (type SYMBOL) (allowed-symbols FALSE TRUE) (default FALSE)))
(deftemplate room-distance (slot n (type INTEGER)) (slot room) (slot hops (type INTEGER)))
;;; Object kinds alike enough to offer one for the other (cases/features.yaml, Object).
(deftemplate similar-kind (slot kind) (slot other) (slot distance (type FLOAT INTEGER)))
;;; The rooms the robot reaches without a door (its sub-task target "door:ID") that is stuck.
(deftemplate reachable-without (slot n (type INTEGER)) (slot door) (slot room))
(deftemplate stuck-door (slot n (type INTEGER)) (slot subtask (type INTEGER)))
;;; Where vision looked all round for a kind and did not see it, in this run.
(deftemplate searched (slot kind) (slot room))
;;; A repair or a suggestion was decided for failure n: the plain "try again?" is not needed.
(deftemplate repairing (slot n (type INTEGER)))
(deftemplate outcome (slot success (type SYMBOL) (allowed-symbols FALSE TRUE)))

;;; A question the interaction model put to the user, and the user's understood answer
;;; (engine/understand/answers.py: polarity yes|no|unknown and the value named, if any).
(deftemplate question
  (slot id) (slot topic) (slot text (default ""))
  (slot obj (default "")) (slot offered (default "")) (slot alternative (default ""))
  (slot subtask (type INTEGER) (default 0)) (slot action (default ""))
  (slot attempt (type INTEGER) (default 1))
  (multislot options))
(deftemplate answer
  (slot question) (slot topic) (slot polarity) (slot value (default "")) (slot text (default "")))

;;; Derived facts: the user model's age group; what a leg of the route crosses (a passage is
;;; a door seen from one side); what shape the handled object has (vision, else world model).
(deftemplate age-group (slot user) (slot group))      ; child | adult | elderly | guest | unknown
(deftemplate leg (slot subtask (type INTEGER)) (slot from) (slot to))
(deftemplate leg-door (slot subtask (type INTEGER)) (slot door) (slot hop (type INTEGER)))
(deftemplate known-shape (slot kind) (slot state) (slot shape) (slot source))

;;; ---- the models' output ----------------------------------------------------------------------
;;; kind: an Adaptation kind (engine/decisions.py), or ask, or refuse. args: key value pairs.
;;; For ask, change is the question's text and args hold id and topic; for refuse, change is
;;; the reason. key: what the decision is about, so a rule decides a thing once per run.
;;; priority: the deciding rule's salience (Python sorts by it, then rule, then fact index).
(deftemplate decision
  (slot model) (slot rule) (slot kind)
  (slot change (default "")) (slot why (default ""))
  (multislot args) (multislot options) (multislot key)
  (slot priority (type INTEGER) (default 0)))

;;; "living_room" -> "living room": room and object names as people say them.
(deffunction spaced (?name)
  (bind ?s (str-cat ?name))
  (bind ?out "")
  (loop-for-count (?i 1 (str-length ?s))
    (bind ?c (sub-string ?i ?i ?s))
    (bind ?out (str-cat ?out (if (eq ?c "_") then " " else ?c))))
  ?out)

;;; Only the newest sub-task is current.
(defrule forget-previous-subtask
  (declare (salience 200))
  (current (turn ?now))
  ?old <- (current (turn ?t&:(< ?t ?now)))
  =>
  (retract ?old))

(defrule forget-previous-subtask-actions
  (declare (salience 200))
  (current (turn ?now))
  ?old <- (current-action (turn ?t&:(< ?t ?now)))
  =>
  (retract ?old))

;;; Follow every set-object in the plan's object once, in the order decided, so later rules
;;; see the adapted plan.
(deftemplate applied (slot decision (type INTEGER)))

(defrule track-set-object
  (declare (salience 100))
  ?d <- (decision (kind "set-object") (args "obj" ?k "state" ?s))
  (not (applied (decision =(fact-index ?d))))
  ?p <- (plan-object)
  =>
  (modify ?p (kind ?k) (state ?s))
  (assert (applied (decision (fact-index ?d)))))

;;; A new task run forgets the last one (engine/reuse/models.py calls this instead of reset): the
;;; robot's capabilities and the models' tables (deffacts) stay, so they are asserted once.
;;; The templates it forgets are every deftemplate but those kept, listed at the first run (all
;;; of rules/*.clp is loaded by then, and no rule asserts an ordered fact): one fact-set query
;;; then visits only their facts, not every kept fact too.
(defglobal ?*run-templates* = (create$))
(deffunction forget-run ()
  (if (= (length$ ?*run-templates*) 0) then
    (bind ?keep (create$ capability limit grasp-type similar-kind handles-object subtask-needs
                         retry-offer subtask-says initial-fact))
    (progn$ (?t (get-deftemplate-list))
      (if (not (member$ ?t ?keep)) then (bind ?*run-templates* (create$ ?*run-templates* ?t)))))
  (do-for-all-facts ((?f (expand$ ?*run-templates*))) TRUE (retract ?f)))

;;; The plan's facts go before the plan as it stands now is asserted (engine/reuse/models.py).
(deffunction forget-plan ()
  (do-for-all-facts ((?p plan-subtask)) TRUE (retract ?p)))

;;; Every fact, flat, for CognitiveModels.facts(): per fact index relation slot-count, then per
;;; slot its name, 0 and the value, or 1, the count and the values of a multislot.
(deffunction fact-rows ()
  (bind ?out (create$))
  (progn$ (?f (get-fact-list))
    (bind ?names (fact-slot-names ?f))
    (bind ?out (create$ ?out (fact-index ?f) (fact-relation ?f) (length$ ?names)))
    (progn$ (?s ?names)
      (bind ?v (fact-slot-value ?f ?s))
      (if (multifieldp ?v)
       then (bind ?out (create$ ?out ?s 1 (length$ ?v) ?v))
       else (bind ?out (create$ ?out ?s 0 ?v)))))
  ?out)
