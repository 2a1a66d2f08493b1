;;; The user model (the paper's Table 3): adaptive behaviour per user from their profile
;;; (rules/users.yaml) and the preferences the robot has learned (Fig. 7, steps 18-19).

;;; Age groups: a child is younger than this; elderly from that age on.
(defglobal ?*child-below* = 13 ?*elderly-from* = 65)

;;; ---- who the user is ---------------------------------------------------------------------

(defrule user-is-a-child
  (declare (salience 90))
  (user (id ?u) (age ?a) (relation ?r))
  (test (or (eq ?r "child") (and (>= ?a 0) (< ?a ?*child-below*))))
  =>
  (assert (age-group (user ?u) (group "child"))))

(defrule user-is-elderly
  (declare (salience 90))
  (user (id ?u) (age ?a&:(>= ?a ?*elderly-from*)) (relation ?r&~"child"))
  =>
  (assert (age-group (user ?u) (group "elderly"))))

(defrule user-is-a-guest
  (declare (salience 90))
  (user (id ?u) (age ?a&:(or (< ?a 0) (>= ?a ?*child-below*))) (relation "guest"))
  =>
  (assert (age-group (user ?u) (group "guest"))))

(defrule user-is-an-adult
  (declare (salience 90))
  (user (id ?u) (age ?a&:(and (>= ?a ?*child-below*) (< ?a ?*elderly-from*)))
    (relation ?r&~"child"&~"guest"))
  =>
  (assert (age-group (user ?u) (group "adult"))))

(defrule user-age-is-unknown
  (declare (salience 90))
  (user (id ?u) (age ?a&:(< ?a 0)) (relation ?r&~"child"&~"guest"))
  =>
  (assert (age-group (user ?u) (group "unknown"))))

;;; ---- how to hand over (Fig. 7, steps 18-19) --------------------------------------------------

(defrule handover-manner-from-profile
  (current (subtask ?st) (name "Handover_object"))
  (current-action (subtask ?st) (name "HandOver") (value ?v))
  (recipient (id ?u))
  (user (id ?u) (manner ?m&~""&~?v))
  (not (decision (rule "handover-manner-from-profile") (key ?st)))
  =>
  (assert (decision (model "user") (rule "handover-manner-from-profile") (kind "set-value")
    (change (str-cat "HandOver := " ?m)) (why (str-cat ?u "'s profile asks for " ?m))
    (args "subtask" (str-cat ?st) "action" "HandOver" "value" ?m) (key ?st))))

;;; An adult member of the household (13 to 64, not a guest) with no manner of their own is
;;; handed things normally; the elderly, guests and the unknown, politely (below).
(defrule handover-normally-for-adult
  (current (subtask ?st) (name "Handover_object"))
  (current-action (subtask ?st) (name "HandOver") (value ?v&~"normally"))
  (recipient (id ?u))
  (user (id ?u) (age ?a) (manner ""))
  (age-group (user ?u) (group "adult"))
  (not (decision (rule "handover-normally-for-adult") (key ?st)))
  =>
  (assert (decision (model "user") (rule "handover-normally-for-adult") (kind "set-value")
    (change "HandOver := normally")
    (why (str-cat ?u " is " ?a " years old: no polite manner needed"))
    (args "subtask" (str-cat ?st) "action" "HandOver" "value" "normally") (key ?st))))

(defrule handover-politely-for-elderly-or-guest
  (current (subtask ?st) (name "Handover_object"))
  (current-action (subtask ?st) (name "HandOver") (value ?v&~"politely"))
  (recipient (id ?u))
  (user (id ?u) (manner ""))
  (age-group (user ?u) (group ?g&"elderly"|"guest"|"unknown"))
  (not (decision (rule "handover-politely-for-elderly-or-guest") (key ?st)))
  =>
  (assert (decision (model "user") (rule "handover-politely-for-elderly-or-guest") (kind "set-value")
    (change "HandOver := politely")
    (why (str-cat ?u (if (eq ?g "elderly") then " is elderly"
                      else (if (eq ?g "guest") then " is a guest" else "'s age is unknown"))
                  ": hand over politely"))
    (args "subtask" (str-cat ?st) "action" "HandOver" "value" "politely") (key ?st))))

(defrule handover-carefully-for-child
  (current (subtask ?st) (name "Handover_object"))
  (current-action (subtask ?st) (name "HandOver") (value ?v&~"carefully"))
  (recipient (id ?u))
  (user (id ?u) (manner ""))
  (age-group (user ?u) (group "child"))
  (not (decision (rule "handover-carefully-for-child") (key ?st)))
  =>
  (assert (decision (model "user") (rule "handover-carefully-for-child") (kind "set-value")
    (change "HandOver := carefully") (why (str-cat ?u " is a child: hand over slowly, low and held"))
    (args "subtask" (str-cat ?st) "action" "HandOver" "value" "carefully") (key ?st))))

;;; ---- known preferences and learning them -----------------------------------------------------

;;; The user accepted this substitution before: adapt without asking again.
(defrule apply-known-state-preference
  (declare (salience 10))
  (percept (found TRUE) (kind ?k) (state ?s&~""))
  (plan-object (kind ?k) (state ?p&~""&~?s))
  (context (user ?u))
  (preference (user ?u) (key ?key&:(eq ?key (str-cat "accept-state:" ?k ":" ?p))) (value ?s))
  (not (decision (rule "apply-known-state-preference") (key ?k ?p ?s)))
  =>
  (assert (decision (model "user") (rule "apply-known-state-preference") (kind "set-object")
    (change (str-cat ?k "/" ?p " -> " ?k "/" ?s))
    (why (str-cat ?u " accepted a " ?s " of " ?k " instead of a " ?p " before"))
    (args "obj" ?k "state" ?s) (key ?k ?p ?s) (priority 10))))

(defrule learn-accepted-substitution
  (outcome (success TRUE))
  (answer (question ?id) (topic "object-state") (polarity "yes"))
  (question (id ?id) (obj ?k) (offered ?s) (alternative ?p))
  (context (user ?u))
  (not (preference (user ?u) (key ?key&:(eq ?key (str-cat "accept-state:" ?k ":" ?p))) (value ?s)))
  (not (decision (rule "learn-accepted-substitution") (key ?k ?p)))
  =>
  (bind ?key (str-cat "accept-state:" ?k ":" ?p))
  (assert (decision (model "user") (rule "learn-accepted-substitution") (kind "set-preference")
    (change (str-cat "remember: " ?u " accepts a " ?s " of " ?k " for a " ?p))
    (why "you accepted the substitution and the task succeeded")
    (args "user" ?u "key" ?key "value" ?s) (key ?k ?p))))

;;; The household's names for things: a command named a thing in words the robot did not know
;;; ("dispose of that fizzy drink can"), the user said which when asked, and the task went well:
;;; those words are that thing from now on, for the whole household (Session reads `thing:`
;;; preferences into the lexicon); `idro users forget USER "thing:WORDS"` undoes it.
(defrule learn-the-households-name-for-a-thing
  (outcome (success TRUE))
  (decision (rule "set-object-from-named-object") (args "obj" ?v&~"" $?))
  (query (unnamed ?w&~""))
  (context (user ?u))
  (not (preference (user ?u) (key ?k&:(eq ?k (str-cat "thing:" ?w)))))
  (not (decision (rule "learn-the-households-name-for-a-thing")))
  =>
  (assert (decision (model "user") (rule "learn-the-households-name-for-a-thing") (kind "set-preference")
    (change (str-cat "remember: '" ?w "' is the " (spaced ?v)))
    (why (str-cat "you said the " (spaced ?v) " when asked what '" ?w "' was, and it went well"))
    (args "user" ?u "key" (str-cat "thing:" ?w) "value" ?v) (key ?w))))

;;; A standing consent: the user said yes to vacuuming this room late, and it went well. Asking
;;; again each night would be a question the answer to which the robot already knows; the decision
;;; still shows in the trace, and `idro users forget USER consent:late-vacuuming:ROOM` undoes it.
(defrule vacuum-late-with-standing-consent
  (declare (salience 20))      ; before the needs model's ask-before-vacuuming-late (salience 10)
  (query (category "Vacuuming"))
  (context (user ?u) (time ?t) (minutes ?m&:(is-late ?m)))
  (subtask (name "Clean_area") (target ?room))
  (preference (user ?u) (key ?key&:(eq ?key (str-cat "consent:late-vacuuming:" ?room))) (value "yes"))
  (not (decision (rule "vacuum-late-with-standing-consent")))
  =>
  (assert (decision (model "user") (rule "vacuum-late-with-standing-consent") (kind "note")
    (change (str-cat "vacuum the " (spaced ?room) " at " ?t " without asking"))
    (why (str-cat ?u " said yes to vacuuming the " (spaced ?room) " late before"))
    (key ?room) (priority 20))))

;;; A child's yes lets the robot vacuum this once; it is no standing consent for the household.
(defrule learn-consent-to-vacuum-late
  (outcome (success TRUE))
  (answer (question ?id) (topic "late-night") (polarity "yes"))
  (question (id ?id) (topic "late-night") (obj ?room&~""))
  (context (user ?u))
  (age-group (user ?u) (group ?g&~"child"))
  (not (preference (user ?u) (key ?k&:(eq ?k (str-cat "consent:late-vacuuming:" ?room))) (value "yes")))
  (not (decision (rule "learn-consent-to-vacuum-late")))
  =>
  (assert (decision (model "user") (rule "learn-consent-to-vacuum-late") (kind "set-preference")
    (change (str-cat "remember: " ?u " is fine with vacuuming the " (spaced ?room) " late"))
    (why "you said yes to vacuuming late and the task succeeded")
    (args "user" ?u "key" (str-cat "consent:late-vacuuming:" ?room) "value" "yes") (key ?room))))
