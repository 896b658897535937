; No key opens l2: its goal fact is unreachable even ignoring delete effects.
(define (problem missing-key)
  (:domain locks)
  (:objects k1 - key l1 l2 - lock)
  (:init (have k1) (opens k1 l1))
  (:goal (and (open l1) (open l2))))
