; Blocks world without 'clear': a block is free when nothing is (not (covered ?x)),
; the hand is free when (not (busy)); stacking needs two different blocks.
(define (domain blocks-neg)
  (:requirements :strips :typing :negative-preconditions :equality)
  (:types block)
  (:constants table - block)
  (:predicates (on ?x ?y - block) (covered ?x - block) (holding ?x - block) (busy))
  (:action unstack
    :parameters (?x ?y - block)
    :precondition (and (on ?x ?y) (not (covered ?x)) (not (busy)) (not (= ?x table)))
    :effect (and (holding ?x) (busy) (not (on ?x ?y)) (not (covered ?y))))
  (:action stack
    :parameters (?x ?y - block)
    :precondition (and (holding ?x) (not (covered ?y)) (not (= ?x ?y)))
    :effect (and (on ?x ?y) (covered ?y) (not (holding ?x)) (not (busy))))
  (:action put-on-table
    :parameters (?x - block)
    :precondition (and (holding ?x))
    :effect (and (on ?x table) (not (holding ?x)) (not (busy)))))
