#!/usr/bin/env bash
# CLI tests of `lgp plan` (and a smoke run of `lgp bench endspace`).  Usage: plan_test.sh LGP SOURCE_DIR WORK_DIR CASE
# (harness: cli_lib.sh)
source "$(dirname "$0")/cli_lib.sh" "$@"
tower3=$src/assets/scenes/tower3.yaml
fixtures=(bad.pddl scene.yaml)

case $case in
  plan_summary_and_json)
    expect 0 plan "$tower3" --seed 1 --json "$work/plan.json"
    contains "$work/out" "lgp plan tower3: guided search, seed 1, 1 thread"
    contains "$work/out" "best       feasible: r = 30.6"
    contains "$work/out" "(place-board-on-1 board1 table cyl"
    contains "$work/out" "wrote $work/plan.json"
    [ "$(json_get "$work/plan.json" 'd["version"], d["objective"], d["seed"], d["best"]["levels"]["1"]["status"], d["best"]["levels"]["2"]["status"], d["best"]["levels"]["3"]["status"], d["levels_requested"], d["best_index"]')" = \
      "2 tower 1 feasible feasible feasible 3 0" ] || fail "unexpected JSON header: $(head -c 300 "$work/plan.json")"
    # The full path: 3 actions, 20 slices per pick and per place, every body in every slice.
    [ "$(json_get "$work/plan.json" 'len(d["best"]["trajectory"]["slices"]), len(d["best"]["trajectory"]["phases"]), len(d["best"]["trajectory"]["slices"][0]["bodies"])')" = \
      "120 6 5" ] || fail "unexpected trajectory: $(json_get "$work/plan.json" 'd["best"]["trajectory"]["phases"]')"
    contains "$work/err" "level 3    candidate from iteration 0 (3 actions): feasible"
    contains "$work/err" "refined    1 candidate: 0 refuted"
    [ "$(json_get "$work/plan.json" 'd["search"]["refinements"], d["best"]["refinement"]["refuted"], d["best"]["refinement"]["failed_level"]')" = \
      "1 False None" ] || fail "refinement fields: $(json_get "$work/plan.json" 'd["search"]')"
    contains "$work/out" "path       120 slices of 0.1 s"
    # Level 1 only: no levels 2 and 3, no trajectory.
    expect 0 plan "$tower3" --seed 1 --levels 1 --json "$work/l1.json"
    [ "$(json_get "$work/l1.json" 'd["best"]["levels"]["2"]["status"], "trajectory" in d["best"]')" = \
      "not requested False" ] || fail "--levels 1 ran more"
    expect 2 plan "$tower3" --levels 4
    contains "$work/err" "--levels"
    [ "$(json_get "$work/plan.json" 'len(d["best"]["objects"])')" = 5 ] || fail "objects"
    [ "$(json_get "$work/plan.json" 'round(d["best"]["levels"]["1"]["reward"], 6)')" = 30.6 ] || fail "reward"
    [ "$(json_get "$work/plan.json" 'all(k in d["search"] for k in ["iterations", "rollouts", "nodes", "cache_hits", "seconds"]) and all(k in d["levels"]["1"] for k in ["evaluations", "median_seconds", "max_seconds"])')" = \
      True ] || fail "search or levels fields missing: $(json_get "$work/plan.json" 'd["search"], d["levels"]')"
    [ "$(json_get "$work/plan.json" 'sorted(d["best"]["objects"][2].keys())')" = \
      "['kind', 'mass', 'name', 'position', 'quaternion', 'shape']" ] || fail "object fields"
    ;;
  plan_goes_on_after_a_refutation)
    # A generated problem whose best candidate misses level 2 by 3.3 mm (a grasp on a board
    # beside another): without the near-miss repairs it is refuted, the search goes on, and
    # when its budget ends the next best is refined and is the plan (docs/search.md, the
    # multi-bound search). With them the first candidate is repaired by clearance.
    expect 0 gen --objects 20 --seed 107 --blocks 0.4 --cylinders 0.3 --cup -o "$work/b20.yaml"
    expect 0 plan "$work/b20.yaml" --repairs none --json "$work/b20.json"
    [ "$(json_get "$work/b20.json" 'd["search"]["refuted"] >= 1, d["best_index"] is not None, d["best"]["levels"]["3"]["status"]')" = \
      "True True feasible" ] || fail "no plan after the refutation: $(json_get "$work/b20.json" 'd["search"]')"
    # The refuted candidate is kept, ranked after the plan, with the level that failed, and no
    # repair was tried.
    [ "$(json_get "$work/b20.json" 'sorted(set(c["refinement"]["failed_level"] for c in d["candidates"] if "refinement" in c and c["refinement"]["refuted"]))')" = \
      "[2]" ] || fail "the refuted candidate: $(json_get "$work/b20.json" '[c.get("refinement") for c in d["candidates"]]')"
    ! grep -q -F "repair   " "$work/err" || fail "a repair was tried: $(cat "$work/err")"
    expect 2 plan "$work/b20.yaml" --levels 1 --repairs none
    contains "$work/err" "'--repairs': has no effect with --levels 1"
    expect 2 plan "$work/b20.yaml" --repairs starts,bogus
    contains "$work/err" "'--repairs': 'bogus' is no repair"
    expect 2 plan "$work/b20.yaml" --repairs clearance,clearance
    contains "$work/err" "'clearance' is named twice"
    expect 2 plan "$work/b20.yaml" --repairs ""
    contains "$work/err" "'--repairs': an empty value was given"
    # In the Release build (the arithmetic the miss was recorded with; an AddressSanitizer
    # build rounds along other paths) the repairs make the first candidate the plan.
    if ! ldd "$program" | grep -q libasan; then
      expect 0 plan "$work/b20.yaml" --json "$work/b20r.json"
      contains "$work/err" "1 passed after a near-miss repair"
      contains "$work/err" "repair   clearance board5 / board4 8.5 mm: levels 2-3 feasible"
    fi
    ;;
  plan_urdf_robot)
    # tower6 with the paper's robot read from its URDF plans through level 3, stands, and its
    # path keeps the approach rule.
    expect 0 plan "$src/assets/scenes/tower6-urdf.yaml" -q --json "$work/u.json"
    [ "$(json_get "$work/u.json" 'd["best"]["levels"]["3"]["status"], len(d["best"]["trajectory"]["slices"][0]["robot"])')" = \
      "feasible 12" ] || fail "URDF robot plan: $(json_get "$work/u.json" 'd["best"]["levels"]')"
    expect 0 verify "$work/u.json" --scene "$src/assets/scenes/tower6-urdf.yaml"
    contains "$work/out" "motion     keeps the rules: 10 approach and retreat windows"
    ;;
  plan_panda)
    # tower6's pieces built by the Panda on its mobile base (assets/robots/panda_mobile.urdf):
    # through level 3, the plan stands, and its path keeps the approach rule and the arm's
    # velocity and acceleration limits (lgp verify --scene).
    expect 0 plan "$src/assets/scenes/tower6-panda.yaml" -q --json "$work/pa.json"
    [ "$(json_get "$work/pa.json" 'd["best"]["levels"]["3"]["status"], len(d["best"]["trajectory"]["slices"][0]["robot"]), len(d["best"]["actions"]) >= 4')" = \
      "feasible 11 True" ] || fail "Panda plan: $(json_get "$work/pa.json" 'd["best"]["levels"]')"
    expect 0 verify "$work/pa.json" --scene "$src/assets/scenes/tower6-panda.yaml"
    contains "$work/out" "verdict    stands"
    contains "$work/out" "motion     keeps the rules"
    ;;
  plan_flags_override_scene)
    expect 0 plan "$tower3" --mode random --rollouts 7 --threads 2 --seed 3 -q --no-bound-stop \
      --json "$work/p.json"
    [ "$(json_get "$work/p.json" 'd["search"]["iterations"], d["options"]["threads"], d["options"]["mode"], d["search"]["stop"]')" = \
      "7 2 random rollouts" ] || fail "flags not applied: $(json_get "$work/p.json" 'd["options"]')"
    # defaults come from the scene's planner block: rollouts 100, seed 0, threads 1
    sed -e 's/^  rollouts: 100/  rollouts: 4/' -e 's/^  seed: 0/  seed: 9/' "$tower3" \
      | sed -e "s#^domain: .*#domain: $src/assets/domains/tower.pddl#" >"$work/scene.yaml"
    expect 0 plan "$work/scene.yaml" --mode random --no-bound-stop --json "$work/d.json"
    [ "$(json_get "$work/d.json" 'd["search"]["iterations"], d["seed"], d["options"]["threads"]')" = \
      "4 9 1" ] || fail "scene defaults not used: $(json_get "$work/d.json" 'd["options"]')"
    ;;
  plan_time_budget)
    # random100's end spaces take 0.1-0.7 s each and simplifying a 100-action rollout takes
    # about 100 of them: the 1 s budget must stop both (within one Newton iteration) and say so.
    start=$(date +%s.%N)
    "$program" plan "$src/assets/scenes/random100.yaml" --mode random --rollouts 1000 --threads 2 \
      --levels 1 --seconds 1 -q --json "$work/t.json" >"$work/out" 2>"$work/err"
    got=$?
    took=$(python3 -c "import sys; print(float(sys.argv[2]) - float(sys.argv[1]))" "$start" "$(date +%s.%N)")
    [ "$got" -le 1 ] || fail "lgp plan exited $got; stderr: $(cat "$work/err")"
    python3 -c "import sys; sys.exit(0 if float(sys.argv[1]) < 10 else 1)" "$took" \
      || fail "a 1 s budget took $took s"
    contains "$work/out" "(stopped: seconds)"
    contains "$work/out" "budget     the time budget of 1 s ran out: "
    [ "$(json_get "$work/t.json" 'd["search"]["stop"]')" = seconds ] || fail "stop not seconds"
    # The solves the budget stopped: the same count in the JSON as on the budget line.
    n=$(json_get "$work/t.json" 'd["search"]["interrupted"]')
    contains "$work/out" "ran out: $n solve"
    ;;
  plan_same_seed_same_plan)
    expect 0 plan "$tower3" --mode random --rollouts 30 --seed 5 --json "$work/a.json"
    expect 0 plan "$tower3" --mode random --rollouts 30 --seed 5 --json "$work/b.json"
    strip='json.dumps([d["best"], d["candidates"], d["search"]["nodes"], d["search"]["cache_hits"]])'
    a=$(python3 -c "import json,sys; d=json.load(open(sys.argv[1])); [c['levels'][l].pop('solver', None) for c in [d['best']]+d['candidates'] for l in '123']; print($strip)" "$work/a.json")
    b=$(python3 -c "import json,sys; d=json.load(open(sys.argv[1])); [c['levels'][l].pop('solver', None) for c in [d['best']]+d['candidates'] for l in '123']; print($strip)" "$work/b.json")
    [ "$a" = "$b" ] || fail "the same seed gave different plans"
    ;;
  plan_exhaustion_b3)
    # Issue #14 item 8: "exhausted" means every reachable final state was evaluated. This problem
    # has 6 (the start; cyl1, block1 or both on the build table; the cup on block1, with or
    # without cyl1): the search used to stop "exhausted" after 3 solves, having seen only the
    # ends of its full rollouts.
    expect 0 gen --objects 3 --seed 7165407 --blocks 0.3 --cylinders 0.4 --cup \
      --domain "$src/assets/domains/tower.pddl" -o "$work/b3.yaml"
    for mode in guided mcts; do
      expect 0 plan "$work/b3.yaml" --rollouts 50 --mode $mode -q --levels 1
      contains "$work/out" "(stopped: exhausted)"
      contains "$work/out" "level 1    6 solves (4 feasible)"
      contains "$work/out" "best       feasible"
    done
    rm "$work/b3.yaml"
    ;;
  plan_bad_input)
    out=$work/plan.json
    expect 2 plan "$work/missing.yaml" --json "$out"
    contains "$work/err" "missing.yaml"
    nothing_written "missing scene"
    expect 2 plan "$src/tests/data/scenes/missing_domain.yaml" --json "$out"
    contains "$work/err" "missing.pddl"
    nothing_written "missing domain"
    expect 2 plan "$src/tests/data/scenes/malformed_yaml.yaml" --json "$out"
    nothing_written "malformed scene"
    # a domain that parses but is not the tower domain
    printf '(define (domain other)\n  (:requirements :strips)\n  (:predicates (p))\n)\n' >"$work/bad.pddl"
    sed -e "s#^domain: .*#domain: $work/bad.pddl#" "$tower3" >"$work/scene.yaml"
    expect 2 plan "$work/scene.yaml" --json "$out"
    contains "$work/err" "the tower domain needs"
    nothing_written "wrong domain"
    # a syntax error in the domain names the file and the line
    printf '(define (domain tower)\n  (:requirements :strips)\n  (:predicates (p)\n' >"$work/bad.pddl"
    expect 2 plan "$work/scene.yaml" --json "$out"
    contains "$work/err" "bad.pddl"
    nothing_written "broken domain"
    while IFS= read -r flags; do
      # shellcheck disable=SC2086  # the flags are split on purpose
      expect 2 plan "$tower3" $flags --json "$out"
      nothing_written "lgp plan $flags"
    done <<EOF2
--rollouts 0
--rollouts abc
--seconds 0
--seconds -1
--threads 300
--threads -2
--seed -3
--seed x
--max-depth 0
--mode uct
--exploration -1
--top 0
--no-such-flag
EOF2
    expect 2 plan "$tower3" --mode uct
    contains "$work/err" "'--mode': guided, mcts or random expected, got 'uct'"
    # the search's one check of its options, reported under the flag that set the field
    expect 2 plan "$tower3" --threads 300
    contains "$work/err" "'--threads': threads must be in 1..256, got 300 (--threads 0: all cores)"
    expect 2 plan "$tower3" --mode mcts --rollout-stop 1
    contains "$work/err" "'--rollout-stop': rolloutStop must be in [0, 1), got 1.000000"
    expect 2 plan "$tower3" --json "$work/no/such/dir/plan.json"
    nothing_written "unwritable output"
    ;;
  bench_endspace_smoke)
    # not a timing test: the table and the JSON are there, bad flags are refused
    expect 0 bench endspace --min-objects 10 --max-objects 25 --step 15 --seeds 1 --rollouts 1 \
      --domain "$src/assets/domains/tower.pddl" --json "$work/bench.json"
    contains "$work/out" "| <20 | 1 | 1 |"
    contains "$work/out" "| 20-39 | 1 | 1 |"
    contains "$work/out" "| ends: feasible / infeasible / limit | paper's NLP median | stable / paper |"
    [ "$(json_get "$work/bench.json" 'd["benchmark"], len(d["buckets"]), len(d["samples"])')" = \
      "endspace 2 2" ] || fail "bench JSON: $(head -c 400 "$work/bench.json")"
    [ "$(json_get "$work/bench.json" 'sorted(d["buckets"][0]["level1"]["paper_nlp"]["ends"].keys())')" = \
      "['feasible', 'infeasible', 'limit']" ] || fail "bench JSON ends: $(head -c 600 "$work/bench.json")"
    rm "$work/bench.json"
    expect 2 bench endspace --seeds 0 --json "$work/bench.json"
    expect 2 bench endspace --min-objects 50 --max-objects 20 --json "$work/bench.json"
    expect 2 bench endspace --domain "$work/missing.pddl" --json "$work/bench.json"
    nothing_written "bad bench flags"
    ;;
  bench_reach_smoke)
    # not a timing test: small T, both rows reach the target (converged, residual < 1 mm) and
    # the collision row stays clear of the obstacle; --check passes only on that; bad flags
    # are refused with exit 2 and write nothing
    expect 0 bench reach --slices 20 --repeat 1 --check --scene "$src/assets/scenes/reach7.yaml" \
      --json "$work/reach.json"
    contains "$work/out" "| T | collisions | median | target | evaluations | Newton iterations |"
    contains "$work/out" "| 20 | no |"
    contains "$work/out" "| 20 | yes |"
    [ "$(json_get "$work/reach.json" 'd["benchmark"], len(d["rows"]), [r["termination"] for r in d["rows"]], all(r["residual_m"] < 1e-3 for r in d["rows"]), d["rows"][1]["closest_approach_m"] > 0, d["rows"][1]["seconds_collision"] > 0')" = \
      "reach 2 ['converged', 'converged'] True True True" ] || fail "bench JSON: $(head -c 600 "$work/reach.json")"
    rm "$work/reach.json"
    expect 2 bench reach --slices 20,x --json "$work/reach.json"
    expect 2 bench reach --repeat 0 --json "$work/reach.json"
    expect 2 bench reach --scene "$work/missing.yaml" --json "$work/reach.json"
    nothing_written "bad bench flags"
    ;;
  bench_path_smoke)
    # not a timing test: two small problems get keyframes and a path, both feasible, then the
    # Panda's two shipped scenes; the table and the JSON say so; bad flags exit 2 before any work
    # and write nothing
    expect 0 bench path --min-objects 5 --max-objects 6 --step 1 --seeds 1 \
      --domain "$src/assets/domains/tower.pddl" --json "$work/path.json"
    contains "$work/out" "| objects | seed | actions | keyframes |"
    contains "$work/out" "| 6 (tower6-panda) | - | 5 |"
    contains "$work/out" "keyframes: median"
    contains "$work/out" "0 breaches (target: none: met)"
    [ "$(json_get "$work/path.json" 'd["benchmark"], len(d["rows"]), [r["scene"] for r in d["rows"]], [r["path"]["feasible"] for r in d["rows"]], [r["path"]["slices"] == 40 * r["actions"] for r in d["rows"]], d["motion_breaches"]')" = \
      "path 4 ['', '', 'tower6-panda', 'tower12-panda'] [True, True, True, True] [True, True, True, True] 0" ] || fail "bench path JSON: $(head -c 600 "$work/path.json")"
    rm "$work/path.json"
    expect 0 bench path --min-objects 5 --max-objects 5 --seeds 1 --robot-scenes none \
      --domain "$src/assets/domains/tower.pddl" --json "$work/path.json"
    [ "$(json_get "$work/path.json" 'len(d["rows"])')" = "1" ] || fail "--robot-scenes none"
    rm "$work/path.json"
    expect 2 bench path --robot-scenes "$work/missing.yaml" --domain "$src/assets/domains/tower.pddl" \
      --json "$work/path.json"
    expect 2 bench path --min-objects 0 --domain "$src/assets/domains/tower.pddl" --json "$work/path.json"
    expect 2 bench path --domain "$src/assets/domains/tower.pddl" --json "$work/no/such/dir/p.json"
    [ ! -e "$work/path.json" ] || fail "a refused bench wrote its JSON"
    ;;
  bench_repairs_smoke)
    # One blocks-and-cup problem whose best candidate misses level 2 by 3.3 mm (the CLI's
    # plan_goes_on_after_a_refutation): a row for it, the summary, the JSON.
    expect 0 bench repairs --objects 20 --seeds 1 --first-seed 107 --variants blocks-cup \
      --top 1 --domain "$src/assets/domains/tower.pddl" --json "$work/repairs.json"
    contains "$work/out" "| variant | objects | seed | iteration | level | miss | starts | clearance | margins | all, in order |"
    contains "$work/out" "1 problems, 1 candidates refined: "
    [ "$(json_get "$work/repairs.json" 'd["benchmark"], d["problems"], d["refined"]')" = \
      "repairs 1 1" ] || fail "bench JSON: $(head -c 400 "$work/repairs.json")"
    if ! ldd "$program" | grep -q libasan; then
      contains "$work/out" "| blocks-cup | 20 | 107 | 17 | 2 | 3.3 mm | no | yes | yes | clearance |"
      contains "$work/out" "repaired alone: starts 0, clearance 1, margins 1; all three in order: 1 of 1"
    fi
    expect 2 bench repairs --variants bogus
    contains "$work/err" "'--variants': default or blocks-cup expected, got 'bogus'"
    expect 2 bench repairs --top 0
    contains "$work/err" "'--top': 1..100 expected"
    ;;
  bench_quality_smoke)
    # not a timing test: the guided search reaches the bound of 8 objects (depth 7) and its plan
    # stands in the verifier; the paper's random rollouts run beside it; --check passes (level 1
    # only: with levels 2-3 --check has time targets, which a test must not have)
    expect 0 bench quality --objects 8 --seeds 1 --modes guided,random --seconds 5 --check \
      --variants default --levels 1 --robot-scenes none --domain "$src/assets/domains/tower.pddl" \
      --json "$work/quality.json"
    contains "$work/out" "| default | 8 | guided | 1 | 1 | 7.0 | 7 | 100% |"
    contains "$work/out" "stand rate of the guided search's plans (>= 95%): 1/1 = 100.0%: met"
    [ "$(json_get "$work/quality.json" 'd["benchmark"], len(d["rows"]), d["rows"][0]["runs"][0]["stands"]')" = \
      "quality 2 True" ] || fail "bench JSON: $(head -c 400 "$work/quality.json")"
    rm "$work/quality.json"
    # Levels 1-3 on both generator variants and the Panda's two scenes: a plan that passed every
    # level on each problem, and it stands.
    expect 0 bench quality --objects 8 --seeds 1 --modes guided --seconds 5 \
      --domain "$src/assets/domains/tower.pddl" --json "$work/quality.json"
    contains "$work/out" "plans of the guided search (levels 1-3, >= 99% of the problems): 4/4 = 100.0%: met"
    contains "$work/out" "stand rate of the guided search's plans (>= 95%): 4/4 = 100.0%: met"
    [ "$(json_get "$work/quality.json" '[r["variant"] for r in d["rows"]], [r["robot_scene"] for r in d["rows"]], [r["runs"][0]["plan"] for r in d["rows"]], d["rows"][0]["runs"][0]["refinements"] >= 1')" = \
      "['default', 'blocks-cup', 'tower6-panda', 'tower12-panda'] [False, False, True, True] [True, True, True, True] True" ] || fail "bench JSON: $(head -c 400 "$work/quality.json")"
    rm "$work/quality.json"
    expect 2 bench quality --robot-scenes "$work/missing.yaml" --json "$work/quality.json"
    expect 2 bench quality --variants tall --json "$work/quality.json"
    expect 2 bench quality --levels 0 --json "$work/quality.json"
    expect 2 bench quality --modes guided,fast --json "$work/quality.json"
    expect 2 bench quality --stability-margin 0.5 --json "$work/quality.json"
    [ ! -e "$work/quality.json" ] || fail "a refused run wrote its JSON"
    ;;
  bench_rollout_smoke)
    # not a timing test: one row per object count, the JSON, bad flags refused
    expect 0 bench rollout --min-objects 10 --max-objects 20 --step 10 --seeds 1 --rollouts 3 \
      --domain "$src/assets/domains/tower.pddl" --json "$work/rollout.json"
    contains "$work/out" "| 10 | 1 | 3 | 10 |"
    contains "$work/out" "| 20 | 1 | 3 | 20 |"
    [ "$(json_get "$work/rollout.json" 'd["benchmark"], len(d["rows"]), d["rows"][1]["rollouts"]')" = \
      "rollout 2 3" ] || fail "bench JSON: $(head -c 400 "$work/rollout.json")"
    rm "$work/rollout.json"
    expect 2 bench rollout --rollouts 0 --json "$work/rollout.json"
    expect 2 bench rollout --step 0 --json "$work/rollout.json"
    expect 2 bench rollout --domain "$work/missing.pddl" --json "$work/rollout.json"
    nothing_written "bad rollout bench flags"
    ;;
  *)
    fail "unknown case"
    ;;
esac
echo "ok [$case]"
