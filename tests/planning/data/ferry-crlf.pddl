;; A ferry carries cars between ports, one at a time.
;; Written for the tests in the layout IPC files use: upper-case keywords,
;; tabs, CRLF line ends, comments after code and a form feed between sections.
(define (DOMAIN Ferry)
	(:requirements :strips :typing)
	(:types car port - object)
	(:predicates (at-ferry ?p - port)   ; where the ferry is
		     (at ?c - car ?p - port)
		     (empty-ferry)
		     (on ?c - car))

	(:action SAIL
	 :parameters (?from ?to - port)
	 :precondition (and (at-ferry ?from))
	 :effect (and (at-ferry ?to) (not (at-ferry ?from))))

	(:action board
	 :parameters (?c - car ?p - port)
	 :precondition (and (at ?c ?p) (at-ferry ?p) (empty-ferry))
	 :effect (and (on ?c) (not (at ?c ?p)) (not (empty-ferry))))

	(:action debark
	 :parameters (?c - car ?p - port)
	 :precondition (and (on ?c) (at-ferry ?p))
	 :effect (and (at ?c ?p) (empty-ferry) (not (on ?c)))))
