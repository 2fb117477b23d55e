; Blocks world with one move action: typing, a constant, negative preconditions, equality.
; A block is also a place other blocks can go; the table is a constant place that never fills.
(DEFINE (DOMAIN Move-Blocks)
  (:Requirements :STRIPS :typing :negative-preconditions :equality)
  (:types place - object
          block - place)
  (:constants table - place)
  (:predicates (on ?b - block ?p - place)
               (blocked ?p - place))        ; something rests on ?p
  (:action move
    :parameters (?b - block ?from - place ?to - place)
    :precondition (and (on ?b ?from) (not (blocked ?b)) (not (blocked ?to))
                       (not (= ?b ?to)) (not (= ?from ?to)) (not (= ?to table)))
    :effect (and (not (on ?b ?from)) (on ?b ?to) (not (blocked ?from)) (blocked ?to)))
  (:action move-to-table
    :parameters (?b - block ?from - block)
    :precondition (and (on ?b ?from) (not (blocked ?b)))
    :effect (and (not (on ?b ?from)) (on ?b TABLE) (not (blocked ?from)))))
