; The 3-object tower problem of logic_test, written as the scene mapping derives it.
(define (problem tower-3)
  (:domain tower)
  (:objects table_large build - table
            cyl1 cyl2 - cylinder
            board1 - board
            l0 l1 l2 l3 - level)
  (:init (supports table_large cyl1) (supports table_large cyl2) (supports table_large board1)
         (build-site build)
         (free cyl1) (free cyl2)
         (next l0 l1) (next l1 l2) (next l2 l3)
         (depth build l0)))
