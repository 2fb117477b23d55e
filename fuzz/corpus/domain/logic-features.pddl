; Small schemata that exercise each corner of the grounder (compared with brute force).
(define (domain features)
  (:requirements :strips :typing :negative-preconditions :equality :existential-preconditions)
  (:types item thing - object
          gadget - item)
  (:constants home - item)
  (:predicates (p ?x - item) (q ?x - object) (r ?x - item ?y - item)
               (s ?x - object ?y - item ?z - object) (flag))
  (:action self-loop                ; a repeated variable inside one atom
    :parameters (?x - item)
    :precondition (r ?x ?x)
    :effect (not (r ?x ?x)))
  (:action to-home                  ; a constant argument, a trivially true equality
    :parameters (?x - item)
    :precondition (and (r ?x home) (= ?x ?x))
    :effect (p ?x))
  (:action away                     ; negated atoms over two variables, inequality to a constant
    :parameters (?x - item ?y - item)
    :precondition (and (r ?x ?y) (not (= ?y home)) (not (p ?y)) (not (r ?y ?x)))
    :effect (and (r ?y ?x) (not (r ?x ?y))))
  (:action toggle                   ; no parameters
    :parameters ()
    :precondition (not (flag))
    :effect (flag))
  (:action same                     ; equality between variables
    :parameters (?x - item ?y - item)
    :precondition (and (p ?x) (p ?y) (= ?x ?y))
    :effect (q ?x))
  (:action unbound                  ; ?y only in a negated atom, ?z in nothing
    :parameters (?x - gadget ?y - item ?z - thing)
    :precondition (and (p ?x) (not (r ?x ?y)))
    :effect (r ?x ?y))
  (:action triple                   ; a ternary join with a supertype variable
    :parameters (?a - object ?b - item ?c - item)
    :precondition (and (s ?a ?b ?c) (r ?b ?c) (not (= ?b ?c)) (q ?a))
    :effect (not (q ?a)))
  (:action echo                     ; a repeated variable inside a join over two variables
    :parameters (?a - object ?b - item)
    :precondition (s ?a ?b ?a)
    :effect (q ?a))
  (:action is-home                  ; equality with a constant
    :parameters (?x - item)
    :precondition (and (= ?x home) (p ?x))
    :effect (not (p ?x)))
  (:action lonely                   ; negated existentials: a narrower type, a constant
    :parameters (?x - item)
    :precondition (and (p ?x) (not (exists (?y - gadget) (r ?x ?y)))
                       (not (exists (?z - object) (s ?z home ?x))))
    :effect (q ?x))
  (:action quiet                    ; a negated existential without parameters
    :parameters ()
    :precondition (not (exists (?x - item ?y - item) (r ?x ?y)))
    :effect (flag))
  (:action unlinked                 ; a negated existential over two parameters
    :parameters (?x - item ?y - item)
    :precondition (and (p ?x) (p ?y) (not (exists (?z - object) (s ?z ?x ?y))))
    :effect (r ?x ?y))
  (:action never
    :parameters (?x - item)
    :precondition (not (= ?x ?x))
    :effect (flag)))
