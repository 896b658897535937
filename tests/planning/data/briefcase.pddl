; ADL: forall + when effects, exists/imply/or preconditions, either types, constants
(define (domain briefcase)
  (:requirements :adl)
  (:types location portable - object
          book tool - portable)
  (:constants office - location)
  (:predicates (at-case ?l - location) (at ?p - portable ?l - location)
               (in ?p - portable) (open) (fragile ?p - portable)
               (alarm ?l - location))
  (:action move
    :parameters (?from ?to - location)
    :precondition (and (at-case ?from) (not (= ?from ?to))
                       (imply (open) (not (exists (?p - portable) (in ?p)))))
    :effect (and (at-case ?to) (not (at-case ?from))
                 (forall (?p - portable)
                   (when (in ?p) (and (at ?p ?to) (not (at ?p ?from)))))))
  (:action put-in
    :parameters (?p - (either book tool) ?l - location)
    :precondition (and (at ?p ?l) (at-case ?l) (not (in ?p)) (open))
    :effect (in ?p))
  (:action take-out
    :parameters (?p - portable)
    :precondition (and (in ?p) (open))
    :effect (not (in ?p)))
  (:action toggle
    :parameters ()
    :precondition (or (at-case office) (forall (?l - location) (not (alarm ?l))))
    :effect (and (when (open) (not (open))) (when (not (open)) (open)))))
