#!/usr/bin/env bash
# CLI tests of `lgp soak` (docs/reliability.md): a tiny soak passes with a line per problem and
# a summary; a child that hangs past --timeout is a finding kept with its scene and flags (exit
# 1); bad flags exit 2 before any problem runs.  Usage: soak_test.sh LGP SOURCE_DIR WORK_DIR CASE
# (harness: cli_lib.sh)
source "$(dirname "$0")/cli_lib.sh" "$@"
cd "$src" || fail "no source dir $src"

case $case in
  soak_tiny_passes)
    # Problems of 1-6 objects, every generator option and search mode drawn from the seed.
    expect 0 soak --problems 4 --seed 3 --max-objects 6 --max-rollouts 5 --keep "$work/keep" \
      --work-dir "$work/run"
    contains "$work/out" "lgp soak: 4 problems, seed 3, 1-6 objects, levels 1-1, up to 5 rollouts"
    for i in 1 2 3 4; do
      grep -q -E "^$i/4  [1-6] objects?, cyl [0-9.]+ blk [0-9.]+.*, (guided|mcts|random) t[12] r[1-5] +(feasible|infeasible) " \
        "$work/out" || fail "no line for problem $i: $(cat "$work/out")"
    done
    grep -q -E "^soak       4 problems: 0 with findings, [0-4] feasible, [0-4] infeasible; 0 timed out" \
      "$work/out" || fail "summary: $(cat "$work/out")"
    [ -z "$(ls -A "$work/keep")" ] || fail "a passing soak kept: $(ls "$work/keep")"
    [ -z "$(ls -A "$work/run")" ] || fail "a passing soak left: $(ls "$work/run")"
    ;;
  soak_timeout_is_a_finding)
    # 1 ms is too short for any child: each is killed, reported, and kept replayable.
    expect 1 soak --problems 2 --seed 3 --max-objects 6 --timeout 0.001 --keep "$work/keep"
    grep -q -E "^1/2  .* FINDING " "$work/out" || fail "no finding line: $(cat "$work/out")"
    contains "$work/out" "    lgp gen: timed out after"
    contains "$work/out" "    kept in $work/keep/problem-1"
    contains "$work/out" "soak       2 problems: 2 with findings, 0 feasible, 0 infeasible; 2 timed out"
    for i in 1 2; do
      k=$work/keep/problem-$i
      contains "$k/findings.txt" "lgp gen: timed out after"
      contains "$k/flags.txt" "lgp gen --objects "
      contains "$k/flags.txt" "lgp plan scene.yaml --json plan.json --quiet --mode "
    done
    # The kept flags replay: the problem's scene is generated and planned in its directory.
    k=$work/keep/problem-1
    (cd "$k" && eval "\"$lgp\" gen $(sed -n 's/^lgp gen //p' flags.txt)") >/dev/null ||
      fail "kept gen flags do not replay: $(cat "$k/flags.txt")"
    plan_flags=$(sed -n 's/^lgp plan //p' "$k/flags.txt")
    (cd "$k" && eval "\"$lgp\" plan $plan_flags") >/dev/null
    [ $? -le 1 ] || fail "kept plan flags do not replay: $(cat "$k/flags.txt")"
    [ -s "$k/plan.json" ] || fail "the replayed plan wrote no plan.json"
    ;;
  soak_bad_flags)
    touch "$work/file"
    fixtures=(file)
    for flags in "--problems 0" "--seed -3" "--seed x" "--levels 4" "--max-objects 0" \
                 "--max-objects 101" "--max-rollouts 0" "--timeout 0" "--timeout nan"; do
      expect 2 soak $flags --work-dir "$work/run"
      contains "$work/err" "${flags%% *}"
      [ ! -e "$work/run" ] || fail "soak $flags created its work directory"
    done
    expect 2 soak --problems 1 --keep "$work/file"
    contains "$work/err" "'--keep': '$work/file' exists and is not a directory"
    expect 2 soak --problems 1 --work-dir "$work/file"
    contains "$work/err" "'--work-dir': '$work/file' exists and is not a directory"
    nothing_written "soak with bad flags"
    ;;
  *) fail "unknown case" ;;
esac
