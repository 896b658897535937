; tooluse: a robot arm that uses a screwdriver.
; Regions: a spot or a rack is a named region of the scene; the one surface,
; `table`, is the rest of the table top (loose objects lying anywhere else on
; it can be picked up, nothing is put down there on purpose).
; Typed STRIPS with negative preconditions, equality, disjunctions and universal
; quantifiers (for `obstructs`). Each action schema is bound to one motion skill
; (tooluse/skills); the executor checks its effects by perception.
; `(obstructs ?o ?x)` is never perceived: the executor adds it when refining or
; executing an action whose last argument is ?x touched the movable ?o
; (docs/refinement.md). Every action that goes to its last argument ?x needs
; no movable in the way of ?x (other than the object it takes); taking ?o
; clears what ?o obstructed.
(define (domain tooluse)
  (:requirements :strips :typing :negative-preconditions :equality
                 :disjunctive-preconditions :universal-preconditions :conditional-effects)
  (:types
    movable region hole - object
    screw tool - movable
    spot rack surface - region)

  (:predicates
    (handempty)                     ; nothing is welded to the hand
    (holding ?m - movable)          ; ?m is welded to the hand
    (at ?m - movable ?p - region)   ; ?m rests inside the region ?p
    (aligned ?s - screw ?h - hole)  ; the screw tip is in the hole's entry, on its axis
    (occupied ?h - hole)            ; some screw is aligned in the hole
    (screwed ?s - screw ?h - hole)  ; the screw is driven to its seated depth
    (engaged ?t - tool ?s - screw)  ; the tool tip sits in the screw head
    (in-use ?m - movable)           ; the tool ?m is engaged with some screw (only tools are)
    (inserted ?m - movable)         ; the held screw's tip is inside some hole's entry
    (clear ?p - region)             ; no object and no obstacle is in the region ?p
    (fits ?t - tool ?s - screw)     ; static: the tool's tip fits the screw's drive
    (obstructs ?o - movable ?x - object)) ; learnt: ?o is in the way of actions going to ?x

  ; Take a loose screw (or any movable) from a region.
  (:action pick
    :parameters (?s - screw ?p - region)
    :precondition (and (handempty) (at ?s ?p)
                       (forall (?o - movable) (or (= ?o ?s) (not (obstructs ?o ?p)))))
    :effect (and (holding ?s) (not (at ?s ?p)) (not (handempty)) (clear ?p)
                 (forall (?x - object) (not (obstructs ?s ?x)))))

  ; Put what the hand holds down on a table spot.
  (:action place
    :parameters (?m - movable ?p - spot)
    :precondition (and (holding ?m) (clear ?p) (not (in-use ?m)) (not (inserted ?m))
                       (forall (?o - movable) (not (obstructs ?o ?p))))
    :effect (and (at ?m ?p) (handempty) (not (holding ?m)) (not (clear ?p))))

  ; Move the held screw's tip into the hole's entry, on the hole's axis.
  (:action insert
    :parameters (?s - screw ?h - hole)
    :precondition (and (holding ?s) (not (occupied ?h))
                       (forall (?o - movable) (not (obstructs ?o ?h))))
    :effect (and (aligned ?s ?h) (occupied ?h) (inserted ?s)))

  ; Open the hand and leave the aligned screw standing in the hole.
  (:action release
    :parameters (?s - screw ?h - hole)
    :precondition (and (holding ?s) (aligned ?s ?h)
                       (forall (?o - movable) (not (obstructs ?o ?h))))
    :effect (and (handempty) (not (holding ?s)) (not (inserted ?s))))

  ; Take a tool from a region (usually its rack).
  (:action grasp-tool
    :parameters (?t - tool ?p - region)
    :precondition (and (handempty) (at ?t ?p)
                       (forall (?o - movable) (or (= ?o ?t) (not (obstructs ?o ?p)))))
    :effect (and (holding ?t) (not (at ?t ?p)) (not (handempty)) (clear ?p)
                 (forall (?x - object) (not (obstructs ?t ?x)))))

  ; Put the held tool's tip into the head of a screw standing in a hole.
  (:action engage
    :parameters (?t - tool ?s - screw ?h - hole)
    :precondition (and (holding ?t) (fits ?t ?s) (aligned ?s ?h)
                       (not (screwed ?s ?h)) (not (in-use ?t))
                       (forall (?o - movable) (not (obstructs ?o ?h))))
    :effect (and (engaged ?t ?s) (in-use ?t)))

  ; Turn the screw in to its seated depth (ratcheting the wrist as needed).
  (:action drive
    :parameters (?t - tool ?s - screw ?h - hole)
    :precondition (and (holding ?t) (engaged ?t ?s) (aligned ?s ?h)
                       (forall (?o - movable) (not (obstructs ?o ?h))))
    :effect (and (screwed ?s ?h)))

  ; Lift the tool tip out of the screw head.
  (:action disengage
    :parameters (?t - tool ?s - screw)
    :precondition (and (engaged ?t ?s)
                       (forall (?o - movable) (not (obstructs ?o ?s))))
    :effect (and (not (engaged ?t ?s)) (not (in-use ?t))))

  ; Put the held tool back into a rack.
  (:action return-tool
    :parameters (?t - tool ?r - rack)
    :precondition (and (holding ?t) (clear ?r) (not (in-use ?t))
                       (forall (?o - movable) (not (obstructs ?o ?r))))
    :effect (and (at ?t ?r) (handempty) (not (holding ?t)) (not (clear ?r)))))
