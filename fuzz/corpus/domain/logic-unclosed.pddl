(define (domain broken)
  (:predicates (p ?x))
  (:action a
    :parameters (?x)
    :precondition (and (p ?x)
    :effect (not (p ?x)))
