; The planning study's domain (sweeps/planning/pddl_domain.py reads it; `idro export --format
; pddl` writes problems against it): a robot moves between rooms through doors (`connected`
; holds both directions), picks an item up, places it in a room or hands it to the user.
(define (domain bring)
  (:requirements :strips :typing)
  (:types room item)
  (:predicates
    (robot_at ?r - room)
    (at ?o - item ?r - room)
    (connected ?a - room ?b - room)
    (holding ?o - item)
    (hand_empty)
    (user_at ?r - room)
    (user_has ?o - item))
  (:action move
    :parameters (?src - room ?dst - room)
    :precondition (and (robot_at ?src) (connected ?src ?dst))
    :effect (and (not (robot_at ?src)) (robot_at ?dst)))
  (:action pick
    :parameters (?o - item ?r - room)
    :precondition (and (robot_at ?r) (at ?o ?r) (hand_empty))
    :effect (and (not (at ?o ?r)) (not (hand_empty)) (holding ?o)))
  (:action place
    :parameters (?o - item ?r - room)
    :precondition (and (robot_at ?r) (holding ?o))
    :effect (and (not (holding ?o)) (hand_empty) (at ?o ?r)))
  (:action handover
    :parameters (?o - item ?r - room)
    :precondition (and (robot_at ?r) (user_at ?r) (holding ?o))
    :effect (and (not (holding ?o)) (hand_empty) (user_has ?o))))
