(define (problem os-sequencedstrips-p10_2)
(:domain openstacks-sequencedstrips-ADL)
(:objects 
n0 n1 n2 n3 n4 n5 n6 n7 n8 n9 n10  - count
o1 o2 o3 o4 o5 o6 o7 o8 o9 o10  - order
p1 p2 p3 p4 p5 p6 p7 p8 p9 p10  - product

)

(:init
(next-count n0 n1) (next-count n1 n2) (next-count n2 n3) (next-count n3 n4) (next-count n4 n5) (next-count n5 n6) (next-count n6 n7) (next-count n7 n8) (next-count n8 n9) (next-count n9 n10) 
(stacks-avail n0)

(waiting o1)
(includes o1 p3)(includes o1 p4)

(waiting o2)
(includes o2 p1)(includes o2 p6)

(waiting o3)
(includes o3 p8)

(waiting o4)
(includes o4 p3)

(waiting o5)
(includes o5 p4)

(waiting o6)
(includes o6 p5)(includes o6 p10)

(waiting o7)
(includes o7 p9)

(waiting o8)
(includes o8 p2)

(waiting o9)
(includes o9 p7)(includes o9 p10)

(waiting o10)
(includes o10 p2)

(= (total-cost) 0)

)

(:goal
(and
(shipped o1)
(shipped o2)
(shipped o3)
(shipped o4)
(shipped o5)
(shipped o6)
(shipped o7)
(shipped o8)
(shipped o9)
(shipped o10)
))

(:metric minimize (total-cost))

)

