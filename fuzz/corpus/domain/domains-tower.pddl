; Test fixture: a stand-in for assets/domains/tower.pddl, so that the scene tests do not depend
; on the shipped domain. The scene loader only checks that the domain file is readable.
(define (domain tower)
  (:requirements :strips :typing)
  (:types thing - object  block cylinder board cup - thing  table - object)
  (:predicates (supports ?x - object ?y - thing) (free ?x - thing) (done ?x - thing))
)
