;;; The interaction model (the paper's Table 3): when and what to ask or suggest to the user,
;;; and what the user's answer means for the plan. Questions are `question` facts (what an
;;; answer resolves) plus an ask `decision` (what Python shows); answers come back as
;;; `answer` facts, already understood by engine/understand/answers.py.

;;; A question asked this many times without an understood answer ends the task.
(defglobal ?*max-question-attempts* = 3)

;;; Task categories whose command must name an object, and what to ask when it does not.
(deftemplate handles-object (slot category) (slot question))
(deffacts object-questions
  (handles-object (category "Carrying") (question "What should I bring you?"))
  (handles-object (category "Throwing") (question "What should I throw away?"))
  (handles-object (category "PuttingAway") (question "What should I put away?"))
  (handles-object (category "Pushing") (question "What should I push?"))
  (handles-object (category "Pulling") (question "What should I pull?"))
  (handles-object (category "Searching") (question "What should I look for?")))

;;; ---- the command is ambiguous ---------------------------------------------------------------

;;; "Bring me that": a deictic command names no object the robot can resolve.
(defrule ask-which-object-for-deictic-command
  (declare (salience 10))
  (query (category ?c) (obj ""))
  (handles-object (category ?c) (question ?text))
  (not (decision (rule "ask-which-object-for-deictic-command")))
  =>
  (assert (question (id "which-object") (topic "which-object") (text ?text)))
  (assert (decision (model "interaction") (rule "ask-which-object-for-deictic-command") (kind "ask")
    (change ?text) (why "the command names no object (deictic: 'that', 'it')")
    (args "id" "which-object" "topic" "which-object") (priority 10))))

;;; Two objects of the kind the command names, in different states, and the command does not
;;; say which.
(defrule ask-which-state-when-ambiguous
  (declare (salience 10))
  (query (obj ?k&~"") (state ""))
  (thing (kind ?k) (state ?s1&~""))
  (thing (kind ?k) (state ?s2&:(> (str-compare ?s2 ?s1) 0)))
  (not (decision (rule "ask-which-state-when-ambiguous") (key ?k)))
  =>
  (bind ?id (str-cat "which-state:" ?k))
  (bind ?text (str-cat "There is a " ?s1 " and a " ?s2 " of " ?k ". Which one would you like?"))
  (assert (question (id ?id) (topic "which-state") (text ?text) (obj ?k) (options ?s1 ?s2)))
  (assert (decision (model "interaction") (rule "ask-which-state-when-ambiguous") (kind "ask")
    (change ?text) (why (str-cat "two " ?k "s in different states; the command names none"))
    (args "id" ?id "topic" "which-state") (options ?s1 ?s2) (key ?k) (priority 10))))

;;; ---- perception disagrees with the plan (Fig. 7, step 5) -------------------------------------

(defrule ask-when-object-state-differs
  (declare (salience 10))
  (percept (subtask ?st) (found TRUE) (kind ?k) (state ?s&~""))
  (plan-object (kind ?k) (state ?p&~""&~?s))
  (context (user ?u))
  (not (preference (user ?u) (key ?key&:(eq ?key (str-cat "accept-state:" ?k ":" ?p))) (value ?s)))
  (not (decision (rule "ask-when-object-state-differs") (key ?k ?p ?s)))
  =>
  (bind ?id (str-cat "object-state:" ?k ":" ?p ":" ?s))
  (bind ?text (str-cat "I found a " ?s " of " ?k ", not a " ?p ". Is a " ?s " of " ?k " O.K.?"))
  (assert (question (id ?id) (topic "object-state") (text ?text) (obj ?k) (offered ?s)
    (alternative ?p) (subtask ?st) (options ?s ?p)))
  (assert (decision (model "interaction") (rule "ask-when-object-state-differs") (kind "ask")
    (change ?text)
    (why (str-cat "vision sees a " ?s " where the case says " ?p "; the user's preference is unknown"))
    (args "id" ?id "topic" "object-state") (options ?s ?p) (key ?k ?p ?s) (priority 10))))

;;; ---- answers the robot did not understand ----------------------------------------------------

(defrule ask-again-when-answer-unclear
  (declare (salience 10))
  (or (answer (question ?id) (polarity "unknown") (topic ~"which-object"&~"which-state"))
      (and (answer (question ?id) (topic "which-object"|"which-state") (value "")))
      (and (answer (question ?id) (topic "which-state") (value ?v&~""))
           (question (id ?id) (options $?o&:(not (member$ ?v ?o))))))
  (question (id ?id) (topic ?t) (text ?text) (obj ?k) (offered ?off) (alternative ?alt)
    (subtask ?st) (action ?a) (attempt ?n&:(< ?n ?*max-question-attempts*)) (options $?opts))
  (not (decision (rule "ask-again-when-answer-unclear") (key ?id)))
  =>
  (bind ?new (str-cat ?id "#" (+ ?n 1)))
  (bind ?say (str-cat "Sorry, I did not understand. " ?text))
  (assert (question (id ?new) (topic ?t) (text ?text) (obj ?k) (offered ?off) (alternative ?alt)
    (subtask ?st) (action ?a) (attempt (+ ?n 1)) (options ?opts)))
  (assert (decision (model "interaction") (rule "ask-again-when-answer-unclear") (kind "ask")
    (change ?say) (why "the answer did not say yes, no or which")
    (args "id" ?new "topic" ?t) (options ?opts) (key ?id) (priority 10))))

(defrule give-up-when-answers-unclear
  (declare (salience 10))
  (or (answer (question ?id) (polarity "unknown") (topic ~"which-object"&~"which-state"))
      (answer (question ?id) (topic "which-object"|"which-state") (value "")))
  (question (id ?id) (text ?text) (attempt ?n&:(>= ?n ?*max-question-attempts*)))
  (not (decision (rule "give-up-when-answers-unclear")))
  =>
  (assert (decision (model "interaction") (rule "give-up-when-answers-unclear") (kind "refuse")
    (change (str-cat "I did not understand the answers to: " ?text " I stopped."))
    (key ?id) (priority 10))))

;;; ---- a recovery route ran out ----------------------------------------------------------------
;;; The Robot Task Manager reads the answer itself: yes grants one more round of the route,
;;; anything else ends the task as failed; so does the route running out again (no question).
;;; When the task model repaired the plan (rules/repair.clp: a `repairing` fact), nothing is asked.

;;; What the robot offers, by the kind of failure (engine/robot.py FAILURE_KINDS), rather than
;;; a bare "try again?".
(deftemplate retry-offer (slot kind) (slot text))
(deffacts retry-offers
  (retry-offer (kind "not-found") (text "I did not find it where I looked. Shall I look again?"))
  (retry-offer (kind "blocked")
    (text "Something is in my way and I found no way around it. Shall I try again once it is clear?"))
  (retry-offer (kind "no-path")
    (text "I found no way there; something may be in the way. Shall I try again once it is clear?"))
  (retry-offer (kind "stuck")
    (text "The door is stuck and will not move; someone may need to free it. Shall I try it once more?"))
  (retry-offer (kind "lost") (text "I no longer hold it. Shall I look for it and try again?"))
  (retry-offer (kind "slipped") (text "It slipped out of my gripper. Shall I try to grasp it again?"))
  (retry-offer (kind "missed") (text "Shall I try to take it again?")))

;;; What the robot was doing when it failed, as people say it ("I could not grasp the coke"),
;;; not the atomic action's name: per sub-task type a verb, and whether it acts on the plan's
;;; object, the sub-task's place, or nothing.
(deftemplate subtask-says (slot name) (slot verb) (slot on (default "obj")))   ; obj | target | none
(deffacts subtask-phrases
  (subtask-says (name "Find_object") (verb "find"))
  (subtask-says (name "Move_to_location") (verb "get to") (on "target"))
  (subtask-says (name "Grasp_object") (verb "grasp"))
  (subtask-says (name "Throw_object") (verb "throw away"))
  (subtask-says (name "Open_door") (verb "move") (on "target"))
  (subtask-says (name "Handover_object") (verb "hand over"))
  (subtask-says (name "Wait") (verb "wait") (on "none"))
  (subtask-says (name "Get_command") (verb "get an answer from you") (on "none"))
  (subtask-says (name "Push_object") (verb "push"))
  (subtask-says (name "Pull_object") (verb "pull"))
  (subtask-says (name "Clean_area") (verb "vacuum") (on "target"))
  (subtask-says (name "Pour_liquid") (verb "water") (on "target"))
  (subtask-says (name "Place_object") (verb "put down")))

;;; "coke" -> "the coke", "door:kitchen" -> "the kitchen door", "user" -> "you", "" -> "it".
(deffunction said-as (?x)
  (bind ?x (str-cat ?x))
  (if (eq ?x "") then (return "it"))
  (if (eq ?x "user") then (return "you"))
  (if (eq (str-index "door:" ?x) 1)
   then (return (str-cat "the " (spaced (sub-string 6 (str-length ?x) ?x)) " door")))
  (str-cat "the " (spaced ?x)))

(deffunction doing-phrase (?sn ?a ?target ?obj)
  (if (not (any-factp ((?p subtask-says)) (eq ?p:name ?sn)))
   then (return (str-cat "complete " ?a " in " ?sn)))
  (bind ?p (nth$ 1 (find-fact ((?p subtask-says)) (eq ?p:name ?sn))))
  (bind ?on (fact-slot-value ?p on))
  (bind ?what (if (eq ?on "none") then ""
               else (if (and (eq ?on "obj") (neq ?obj "") (neq ?sn "Find_object")) then ?obj
               else (if (and (eq ?sn "Find_object") (neq ?obj "") (neq ?target "user")) then ?obj
               else ?target))))
  (if (eq ?on "none") then (fact-slot-value ?p verb)
   else (str-cat (fact-slot-value ?p verb) " " (said-as ?what))))

(defrule ask-to-retry-when-recovery-exhausted
  (declare (salience 10))
  (failure (n ?n) (subtask ?st) (subtask-name ?sn) (action ?a) (reason ?r) (kind ?fk)
    (target ?tg) (obj ?ob))
  (not (repairing (n ?n)))
  (not (decision (rule "ask-to-retry-when-recovery-exhausted") (key ?st ?a)))
  =>
  (bind ?id (str-cat "retry:" ?st ":" ?a))
  (bind ?offer (if (any-factp ((?o retry-offer)) (eq ?o:kind ?fk))
                then (fact-slot-value (nth$ 1 (find-fact ((?o retry-offer)) (eq ?o:kind ?fk))) text)
                else "Try again?"))
  (bind ?text (str-cat "I could not " (doing-phrase ?sn ?a ?tg ?ob)
                       (if (eq ?r "") then "" else (str-cat " (" ?r ")")) ". " ?offer))
  (assert (question (id ?id) (topic "retry") (text ?text) (subtask ?st) (action ?a)
    (options "yes" "no")))
  (assert (decision (model "interaction") (rule "ask-to-retry-when-recovery-exhausted") (kind "ask")
    (change ?text) (why "the recovery route ran out and no repair applies")
    (args "id" ?id "topic" "retry") (options "yes" "no") (key ?st ?a) (priority 10))))
