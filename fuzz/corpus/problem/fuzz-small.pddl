(define (problem small) (:domain fuzz)
  (:objects b1 b2 - block c1 - cylinder w - board t1 - table l0 l1 - level)
  (:init (free b1) (free c1) (on b2 t1) (depth t1 l0) (next l0 l1) (between b1 c1 w) (done))
  (:goal (and (on b1 c1) (not (free w)))))
