#!/usr/bin/env bash
# Regenerates the seed corpora fuzz/corpus/<target>/ from tests/data and the shipped assets
# (small text files only), keeping the crash-* and leak-* inputs that earlier findings left there.
set -euo pipefail
cd "$(dirname "$0")/.."
for t in scene domain problem mesh urdf; do
  mkdir -p "fuzz/corpus/$t"
  find "fuzz/corpus/$t" -type f ! -name 'crash-*' ! -name 'leak-*' -delete
done
for f in tests/data/scenes/*.yaml assets/scenes/*.yaml; do
  cp "$f" "fuzz/corpus/scene/$(basename "$(dirname "$f")")-$(basename "$f")"
done
for f in assets/domains/*.pddl tests/data/domains/*.pddl tests/data/logic/*.pddl; do
  # A problem file starts with (define (problem ...): those seed the problem target.
  if grep -qi '(problem' "$f"; then dest=problem; else dest=domain; fi
  cp "$f" "fuzz/corpus/$dest/$(basename "$(dirname "$f")")-$(basename "$f")"
done
# Problems for the problem target's fixed domain (fuzz/problem_fuzzer.cpp).
cat >fuzz/corpus/problem/fuzz-small.pddl <<'PDDL'
(define (problem small) (:domain fuzz)
  (:objects b1 b2 - block c1 - cylinder w - board t1 - table l0 l1 - level)
  (:init (free b1) (free c1) (on b2 t1) (depth t1 l0) (next l0 l1) (between b1 c1 w) (done))
  (:goal (and (on b1 c1) (not (free w)))))
PDDL
cat >fuzz/corpus/problem/fuzz-empty-goal.pddl <<'PDDL'
(define (problem e) (:domain fuzz) (:requirements :strips :typing) (:objects x - thing)
  (:init) (:goal (and)))
PDDL
for f in assets/meshes/*.obj tests/data/meshes/*.obj; do
  cp "$f" "fuzz/corpus/mesh/$(basename "$(dirname "$f")")-$(basename "$f")"
done
for f in assets/robots/*.urdf tests/data/urdf/*.urdf tests/data/urdf/bad/*.urdf \
  tests/data/urdf/gripper_description/urdf/*.urdf; do
  cp "$f" "fuzz/corpus/urdf/$(basename "$(dirname "$f")")-$(basename "$f")"
done
du -sh fuzz/corpus/*
