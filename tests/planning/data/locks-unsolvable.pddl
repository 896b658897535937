; Both locks must open but only one key may be used: unsolvable, yet relaxed-reachable.
(define (problem two-locks)
  (:domain locks)
  (:objects k1 k2 - key l1 l2 - lock)
  (:init (have k1) (have k2) (opens k1 l1) (opens k2 l2))
  (:goal (and (open l1) (open l2))))
