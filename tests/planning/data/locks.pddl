; One key use only: a key opens its lock if no key was used yet.
(define (domain locks)
  (:requirements :strips :typing :negative-preconditions)
  (:types key lock)
  (:predicates (have ?k - key) (opens ?k - key ?l - lock) (open ?l - lock) (used))
  (:action use
    :parameters (?k - key ?l - lock)
    :precondition (and (have ?k) (opens ?k ?l) (not (used)))
    :effect (and (open ?l) (used))))
