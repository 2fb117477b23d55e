; Construction rules of the tower experiment (Toussaint, IJCAI 2015, section 5 and appendix).
; PDDL subset: :strips :typing :negative-preconditions :equality :existential-preconditions
; (existentials only negated).
;
; The problem (objects and initial facts) is derived from the scene:
;   every table, board, cylinder, block and cup is an object of its kind;
;   (supports T O) for each object O resting on T initially; (build-site T) for the build table;
;   (free P) for every pillar nothing rests on; levels lvl0 .. lvlN with (next lvli lvli+1) and
;   (depth BUILD lvl0).
; An object is placed at most once (done). Placing it makes it movable (paper 4.1): in the final
; state, movable + supports X Y gives Y a (x, y, phi) joint on X's top face.
; Only a clear object is picked up: every action requires that nothing rests on the object it
; moves, (not (exists (?o - object) (supports ?x ?o))). An object that starts under others (board3
; under the cup in tower12) becomes movable once they have all been moved away. A carrier may
; hold several objects, so "clear" is not a fact an effect could restore; the existential is
; read off the state's supports facts directly. (free P) says a placed pillar carries nothing
; yet: placing a pillar sets it (it was clear), a board or cup on it deletes it.
(define (domain tower)
  (:requirements :strips :typing :negative-preconditions :equality :existential-preconditions)
  (:types table board pillar cup level - object
          cylinder block - pillar)
  (:predicates
    (supports ?below - object ?above - object)  ; ?below carries ?above
    (done ?o - object)                          ; ?o has been placed into the construction
    (movable ?o - object)                       ; ?o's end pose is free on its supporter
    (free ?p - pillar)                          ; nothing rests on the placed pillar ?p
    (build-site ?t - table)
    (depth ?o - object ?l - level)              ; number of levels below the top of ?o
    (next ?l - level ?m - level))

  ; a cylinder or block onto the build table
  (:action place-pillar-on-table
    :parameters (?p - pillar ?from - object ?t - table ?dt - level ?dp - level)
    :precondition (and (build-site ?t) (supports ?from ?p) (not (done ?p))
                       (not (exists (?o - object) (supports ?p ?o)))
                       (depth ?t ?dt) (next ?dt ?dp))
    :effect (and (not (supports ?from ?p)) (supports ?t ?p) (done ?p) (movable ?p) (free ?p)
                 (depth ?p ?dp)))

  ; a cylinder or block onto a placed board
  (:action place-pillar-on-board
    :parameters (?p - pillar ?from - object ?b - board ?db - level ?dp - level)
    :precondition (and (done ?b) (supports ?from ?p) (not (done ?p))
                       (not (exists (?o - object) (supports ?p ?o)))
                       (depth ?b ?db) (next ?db ?dp))
    :effect (and (not (supports ?from ?p)) (supports ?b ?p) (done ?p) (movable ?p) (free ?p)
                 (depth ?p ?dp)))

  ; a board onto one placed cylinder or block
  (:action place-board-on-1
    :parameters (?b - board ?from - object ?p - pillar ?dp - level ?db - level)
    :precondition (and (done ?p) (free ?p) (supports ?from ?b) (not (done ?b))
                       (not (exists (?o - object) (supports ?b ?o)))
                       (depth ?p ?dp) (next ?dp ?db))
    :effect (and (not (supports ?from ?b)) (supports ?p ?b) (not (free ?p)) (done ?b)
                 (movable ?b) (depth ?b ?db)))

  ; a board onto two placed cylinders or blocks of equal depth
  (:action place-board-on-2
    :parameters (?b - board ?from - object ?p1 - pillar ?p2 - pillar ?d - level ?db - level)
    :precondition (and (done ?p1) (done ?p2) (not (= ?p1 ?p2)) (free ?p1) (free ?p2)
                       (depth ?p1 ?d) (depth ?p2 ?d) (next ?d ?db)
                       (supports ?from ?b) (not (done ?b))
                       (not (exists (?o - object) (supports ?b ?o))))
    :effect (and (not (supports ?from ?b)) (supports ?p1 ?b) (supports ?p2 ?b)
                 (not (free ?p1)) (not (free ?p2)) (done ?b) (movable ?b) (depth ?b ?db)))

  ; the cup onto a placed board
  (:action place-cup-on-board
    :parameters (?c - cup ?from - object ?b - board ?db - level ?dc - level)
    :precondition (and (done ?b) (supports ?from ?c) (not (done ?c))
                       (not (exists (?o - object) (supports ?c ?o)))
                       (depth ?b ?db) (next ?db ?dc))
    :effect (and (not (supports ?from ?c)) (supports ?b ?c) (done ?c) (movable ?c)
                 (depth ?c ?dc)))

  ; the cup onto a placed block
  (:action place-cup-on-block
    :parameters (?c - cup ?from - object ?k - block ?dk - level ?dc - level)
    :precondition (and (done ?k) (free ?k) (supports ?from ?c) (not (done ?c))
                       (not (exists (?o - object) (supports ?c ?o)))
                       (depth ?k ?dk) (next ?dk ?dc))
    :effect (and (not (supports ?from ?c)) (supports ?k ?c) (not (free ?k)) (done ?c)
                 (movable ?c) (depth ?c ?dc)))
)
