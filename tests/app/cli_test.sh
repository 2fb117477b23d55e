#!/usr/bin/env bash
# CLI tests of `lgp gen` and `lgp check`.  Usage: cli_test.sh LGP SOURCE_DIR WORK_DIR CASE
# (harness: cli_lib.sh)
source "$(dirname "$0")/cli_lib.sh" "$@"
domain=$src/assets/domains/tower.pddl

case $case in
  gen_bad_flags)
    out=$work/scene.yaml
    while IFS= read -r flags; do
      # shellcheck disable=SC2086  # the flags are split on purpose
      expect 2 gen $flags -o "$out"
      nothing_written "lgp gen $flags"
    done <<EOF2
--objects 0 --domain $domain
--objects 1001 --domain $domain
--objects abc --domain $domain
--objects 10 --cylinders 1.5 --domain $domain
--objects 10 --cylinders -0.1 --domain $domain
--objects 10 --blocks 2 --domain $domain
--objects 10 --cylinders 0.7 --blocks 0.4 --domain $domain
--objects 10 --seed -3 --domain $domain
--objects 10 --domain $work/missing.pddl
--objects 10 --cup-mesh $src/assets/meshes/cup.obj --domain $domain
--objects 10 --cup --cup-mesh $work/missing.obj --domain $domain
--objects 10 --no-such-flag --domain $domain
--objects 10 --reach -0.5 --domain $domain
--objects 10 --reach 11 --domain $domain
--objects 10 --reach nan --domain $domain
EOF2
    expect 2 gen --objects 0 --domain "$domain" -o "$out"
    contains "$work/err" "'--objects': the number of objects must be in 1..1000, got 0"
    expect 2 gen --objects 10 --cylinders 0.7 --blocks 0.4 --domain "$domain" -o "$out"
    contains "$work/err" "'--blocks': --cylinders 0.7 and --blocks 0.4 sum to more than 1"
    expect 2 gen --objects 10 --reach 12 --domain "$domain" -o "$out"
    contains "$work/err" "'--reach': metres in [0, 10] are expected, got 12"
    # The carriage rises by --reach, whatever the pieces (the default 2.5 m).
    expect 0 gen --objects 50 --seed 3 --reach 0.5 --domain "$domain" -o "$work/r.yaml"
    grep -F "upper: [" "$work/r.yaml" | head -1 | grep -q ", 0.5]" ||
      fail "--reach 0.5: $(grep -F "upper:" "$work/r.yaml" | head -2)"
    expect 0 gen --objects 50 --seed 3 --domain "$domain" -o "$work/r.yaml"
    grep -F "upper: [" "$work/r.yaml" | head -1 | grep -q ", 2.5]" ||
      fail "default reach: $(grep -F "upper:" "$work/r.yaml" | head -2)"
    rm -f "$work/r.yaml"
    expect 2 gen --objects 10 --domain "$domain"  # no -o
    nothing_written "lgp gen without -o"
    expect 2 gen --objects 10 --domain "$domain" -o "$work/no/such/dir/scene.yaml"
    nothing_written "lgp gen into a missing directory"
    ;;

  gen_same_seed_same_bytes)
    for flags in "--objects 25 --seed 7" "--objects 40 --seed 3 --blocks 0.3 --cup" \
                 "--objects 12 --seed 5 --cup --cup-mesh $src/assets/meshes/cup.obj"; do
      # shellcheck disable=SC2086
      expect 0 gen $flags --domain "$domain" -o "$work/a.yaml"
      contains "$work/out" "wrote $work/a.yaml"
      # shellcheck disable=SC2086
      expect 0 gen $flags --domain "$domain" -o "$work/b.yaml"
      cmp -s "$work/a.yaml" "$work/b.yaml" || fail "same flags, different bytes: $flags"
      expect 0 check "$work/a.yaml"
    done
    expect 0 gen --objects 25 --seed 7 --domain "$domain" -o "$work/a.yaml"
    expect 0 gen --objects 25 --seed 8 --domain "$domain" -o "$work/b.yaml"
    cmp -s "$work/a.yaml" "$work/b.yaml" && fail "seeds 7 and 8 gave the same scene"
    # Overwriting an existing file is atomic: the old file is replaced, no temporary stays.
    left=$(cd "$work" && ls -A | grep -v -x -e out -e err -e a.yaml -e b.yaml)
    [ -z "$left" ] || fail "temporary files left: $left"
    ;;

  gen_reproduces_random100)
    # From a directory laid out like the source tree, so that the default domain is found
    # (assets/domains/tower.pddl under the working directory) and the relative path is the same.
    mkdir -p "$work/assets/scenes" "$work/assets/domains" && cp "$domain" "$work/assets/domains/"
    (cd "$work" && "$lgp" gen --objects 100 --seed 1 -o assets/scenes/random100.yaml >out 2>err) ||
      fail "lgp gen failed: $(cat "$work/err")"
    cmp "$work/assets/scenes/random100.yaml" "$src/assets/scenes/random100.yaml" ||
      fail "assets/scenes/random100.yaml is not what 'lgp gen --objects 100 --seed 1' writes"
    ;;

  check_summary)
    expect 0 check "$src/assets/scenes/tower3.yaml"
    contains "$work/out" "scene      tower3"
    contains "$work/out" "domain     $domain (6 actions, 7 predicates)"
    contains "$work/out" "logic      "
    contains "$work/out" "objective  tower: support_precision 10, spread_weight 0.3"
    contains "$work/out" "build_table  0.6 x 0.6 x 0.05 m, top at z = 0.6  [build site]"
    contains "$work/out" "cylinder    2  cyl1, cyl2"
    contains "$work/out" "board       1  board1"
    contains "$work/out" "robot      4 links, 15 coordinates"
    contains "$work/out" "base  trans3"
    contains "$work/out" "kinematics 9 frames, 15 configuration coordinates, 12 degrees of freedom"
    contains "$work/out" "planner    rollouts 100, seed 0, threads 1, seconds 60, max_depth 100"
    expect 0 check "$src/assets/scenes/tower12.yaml"
    contains "$work/out" "objective  cup_height (cup 'cup'): "
    contains "$work/out" "cup         1  cup"
    expect 0 check "$src/assets/scenes/reach7.yaml"
    contains "$work/out" "objects    0"
    contains "$work/out" "obstacles  1"
    contains "$work/out" "  obstacle  sphere, radius 0.5 m, centre at (1, -1.5, 0.8)"
    contains "$work/out" "robot      8 links, 7 coordinates"
    ;;

  check_bad_input)
    scenes=$src/tests/data/scenes
    expect 2 check "$scenes/overlap.yaml"
    contains "$work/err" "lgp: error: $scenes/overlap.yaml:24:15: 'objects[1].position': 'board1' overlaps 'cyl1'"
    # bodies on different supporters overlap: named both, the depth, the file and line
    expect 2 check "$scenes/interpenetrating.yaml"
    contains "$work/err" "lgp: error: $scenes/interpenetrating.yaml:31:15: 'objects[2].position': 'block1' overlaps 'board1' (objects[1].position at line 26) by 70 mm"
    [ ! -s "$work/out" ] || fail "lgp check printed a summary of an interpenetrating scene"
    expect 2 check "$scenes/malformed_yaml.yaml"
    contains "$work/err" "$scenes/malformed_yaml.yaml:20:7: malformed YAML"
    expect 2 check "$scenes/missing_domain.yaml"
    contains "$work/err" "'domain': the domain file"
    # The domain is parsed too: a typo in it is reported with its position, and nothing else.
    mkdir -p "$work/bad/scenes" "$work/bad/domains"
    cp "$src/assets/scenes/tower3.yaml" "$work/bad/scenes/"
    sed 's/(free ?p1)/(fre ?p1)/' "$domain" >"$work/bad/domains/tower.pddl"
    expect 2 check "$work/bad/scenes/tower3.yaml"
    contains "$work/err" "tower.pddl:61:65: 'action place-board-on-2: precondition': unknown predicate 'fre'"
    [ ! -s "$work/out" ] || fail "lgp check printed a summary before the domain error"
    expect 2 check "$work/does_not_exist.yaml"
    contains "$work/err" "does_not_exist.yaml: the scene file does not exist"
    expect 2 check
    expect 2 check "$scenes/valid.yaml" extra_argument
    ;;

  *) fail "unknown case" ;;
esac
echo "ok [$case]"
