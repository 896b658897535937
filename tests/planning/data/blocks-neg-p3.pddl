; c on a, a and b on the table; goal: the tower a on b on c.
(define (problem sussman)
  (:domain blocks-neg)
  (:objects a b c - block)
  (:init (on a table) (on b table) (on c a) (covered a))
  (:goal (and (on a b) (on b c))))
