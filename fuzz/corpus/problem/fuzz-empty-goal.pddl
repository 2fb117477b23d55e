(define (problem e) (:domain fuzz) (:requirements :strips :typing) (:objects x - thing)
  (:init) (:goal (and)))
