(define (problem ferry-2-3) (:domain ferry)
  (:objects c1 c2 c3 - car
            Port-A port-b - port)   ; mixed case: PDDL names are case-insensitive
  (:init (at-ferry port-a) (empty-ferry)
         (at c1 port-a) (at c2 port-a) (at C3 PORT-B))
  (:goal (and (at c1 port-b) (at c2 port-b) (at c3 port-a))))
