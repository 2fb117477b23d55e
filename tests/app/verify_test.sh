#!/usr/bin/env bash
# CLI tests of `lgp verify` and `lgp plan --verify` (docs/verify.md).  Usage: verify_test.sh LGP
# SOURCE_DIR WORK_DIR CASE (harness: cli_lib.sh)
source "$(dirname "$0")/cli_lib.sh" "$@"
tower3=$src/assets/scenes/tower3.yaml

# hand_made FILE BOARD_X: a table, a cylinder (r 0.05) at the origin and a board (0.3 x 0.3 x
# 0.02) on it with its centre at x = BOARD_X; the static limit is x = 0.05.
hand_made() {
  cat >"$1" <<EOF2
{"format": "lgp-plan", "version": 1, "scene_name": "hand_made",
 "best": {"actions": [], "objects": [
  {"name": "table", "kind": "table", "shape": {"type": "box", "size": [1.2, 0.8, 0.05]},
   "position": [0, 0, 0.575], "quaternion": [1, 0, 0, 0]},
  {"name": "cyl", "kind": "cylinder", "shape": {"type": "cylinder", "radius": 0.05, "height": 0.2},
   "mass": 0.94, "position": [0, 0, 0.7], "quaternion": [1, 0, 0, 0]},
  {"name": "board", "kind": "board", "shape": {"type": "box", "size": [0.3, 0.3, 0.02]},
   "mass": 1.08, "position": [$2, 0, 0.81], "quaternion": [1, 0, 0, 0]}]}}
EOF2
}

case $case in
  verify_plan_stands)
    expect 0 plan "$tower3" --seed 1 -q --json "$work/plan.json"
    expect 0 verify "$work/plan.json" --json "$work/verified.json"
    contains "$work/out" "lgp verify $work/plan.json: tower3, best (3 actions), 2 tables, 3 objects"
    contains "$work/out" "verdict    stands: 0 of 3 free bodies moved"
    for o in cyl1 cyl2 board1; do contains "$work/out" "  $o "; done
    contains "$work/out" "wrote $work/verified.json"
    [ "$(json_get "$work/verified.json" 'd["verification"]["stands"], d["verification"]["candidate"], len(d["verification"]["objects"]), d["verification"]["seconds_simulated"]')" = \
      "True 0 3 3.0" ] || fail "verification: $(json_get "$work/verified.json" 'd["verification"]')"
    # the rest of the document is unchanged
    [ "$(python3 -c 'import json,sys; a=json.load(open(sys.argv[1])); b=json.load(open(sys.argv[2])); b.pop("verification"); print(a == b)' "$work/plan.json" "$work/verified.json")" = True ] ||
      fail "verify --json changed the plan"
    # a candidate by index, and flags
    expect 0 verify "$work/plan.json" --candidate 0 --seconds 1 --max-displacement 0.01 --max-tilt 5 --friction 0.4
    contains "$work/out" "candidate 0"
    contains "$work/out" "1 s simulated"
    contains "$work/out" "limits 10.0 mm, 5 deg; friction 0.4"
    ;;
  verify_motion)
    # tower3's plan keeps the approach rule and (with --scene) the rate limits; the carriage's
    # limits and a held object pushed 5 mm sideways right after its pick break them, by slice.
    expect 0 plan "$tower3" --seed 1 -q --json "$work/plan.json"
    expect 0 verify "$work/plan.json" --scene "$tower3"
    contains "$work/out" "motion     keeps the rules: 6 approach and retreat windows"
    contains "$work/out" "rates at most 0% (velocity)"
    expect 0 verify "$work/plan.json"
    contains "$work/out" "rate limits not checked (no --scene)"
    python3 - "$work/plan.json" "$work/pushed.json" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
t = d["best"]["trajectory"]
carry = next(p for p in t["phases"] if p["held_body"] >= 0)
s = carry["first_slice"] + 1  # the second slice after the pick
for sl in t["slices"][s:carry["last_slice"] + 1]:
    sl["bodies"][carry["held_body"]][1] += 0.005
json.dump(d, open(sys.argv[2], "w"))
print(s)
PY
    expect 1 verify "$work/pushed.json"
    contains "$work/out" "motion     breaks the rules 1 time"
    grep -q -E "^  slice [0-9]+: the held body moves [4-7]\.[0-9]{2} mm sideways \(limit 2.00 mm per slice\) leaving its pick \(\(" "$work/out" ||
      fail "breach line: $(cat "$work/out")"
    # A scene whose robot is another: bad input, named.
    sed -e "s|^domain: .*|domain: $src/assets/domains/tower.pddl|" \
      -e '/^robot:/,/^planner:/{/^planner:/!d}' "$tower3" >"$work/norobot.yaml"
    expect 2 verify "$work/plan.json" --scene "$work/norobot.yaml"
    contains "$work/err" "--scene"
    contains "$work/err" "not the plan's scene"
    ;;
  verify_board_off_cylinder_falls)
    hand_made "$work/off.json" 0.09
    expect 1 verify "$work/off.json" --json "$work/v.json"
    # the board tips off (and may drag its cylinder along): the worst is the board
    grep -q -E "^verdict    falls: [12] of 2 free bodies moved; worst 'board' moved" "$work/out" ||
      fail "verdict: $(cat "$work/out")"
    grep -q -E '^  board +moved .* MOVED$' "$work/out" || fail "board not marked MOVED: $(cat "$work/out")"
    [ "$(json_get "$work/v.json" 'd["verification"]["stands"], d["verification"]["worst"], [o["name"] for o in d["verification"]["objects"]], d["verification"]["objects"][1]["moved"]')" = \
      "False board ['cyl', 'board'] True" ] || fail "verification: $(json_get "$work/v.json" 'd["verification"]')"
    # the same board over the cylinder's rim, 1 cm inside it, stands
    hand_made "$work/on.json" 0.04
    expect 0 verify "$work/on.json"
    contains "$work/out" "verdict    stands"
    ;;
  verify_bad_input)
    fixtures=(good.json bad.json)
    out=$work/v.json
    hand_made "$work/good.json" 0
    expect 2 verify "$work/missing.json" --json "$out"
    contains "$work/err" "missing.json"
    nothing_written "missing file"
    printf '{"format": "lgp-plan",\n "best": [1,\n' >"$work/bad.json"
    expect 2 verify "$work/bad.json" --json "$out"
    contains "$work/err" "bad.json:3"
    contains "$work/err" "not valid JSON"
    nothing_written "not JSON"
    sed -e 's/"lgp-plan"/"lgp-snapshot"/' "$work/good.json" >"$work/bad.json"
    expect 2 verify "$work/bad.json" --json "$out"
    contains "$work/err" "bad.json: 'format': expected \"lgp-plan\""
    nothing_written "wrong format"
    sed -e 's/"position": \[0, 0, 0.7\]/"position": [0, 0.7]/' "$work/good.json" >"$work/bad.json"
    expect 2 verify "$work/bad.json" --json "$out"
    contains "$work/err" "bad.json: 'best.objects[1].position': expected 3 numbers"
    nothing_written "short position"
    sed -e 's/"shape": {"type": "cylinder", "radius": 0.05,/"shape": {"type": "cylinder",/' "$work/good.json" >"$work/bad.json"
    expect 2 verify "$work/bad.json" --json "$out"
    contains "$work/err" "bad.json: 'best.objects[1].shape.radius': missing; expected a positive number"
    nothing_written "missing radius"
    sed -e 's/"mass": 1.08/"mass": 0/' "$work/good.json" >"$work/bad.json"
    expect 2 verify "$work/bad.json" --json "$out"
    contains "$work/err" "'best.objects[2].mass': expected a positive number"
    nothing_written "zero mass"
    expect 2 verify "$work/good.json" --candidate 3 --json "$out"
    contains "$work/err" "'--candidate': the plan has 0 candidates"
    nothing_written "candidate out of range"
    expect 2 verify "$work/good.json" --json "$work/no/such/dir/v.json"
    contains "$work/err" "'--json'"
    while IFS= read -r flags; do
      # shellcheck disable=SC2086  # the flags are split on purpose
      expect 2 verify "$work/good.json" $flags --json "$out"
      nothing_written "lgp verify $flags"
    done <<EOF2
--seconds 0
--seconds -1
--max-displacement 0
--max-tilt 180
--friction -0.1
--candidate -1
--seconds abc
EOF2
    ;;
  plan_verify_adds_verification)
    expect 0 plan "$tower3" --seed 1 -q --verify --json "$work/plan.json"
    contains "$work/out" "verify     the best end configuration, 3 s of rigid-body physics"
    contains "$work/out" "verdict    stands: 0 of 3 free bodies moved"
    [ "$(json_get "$work/plan.json" 'd["verification"]["stands"], d["verification"]["worst"] in ["cyl1", "cyl2", "board1"], sorted(d["verification"]["thresholds"].items())')" = \
      "True True [('displacement', 0.02), ('tilt_degrees', 10.0)]" ] ||
      fail "verification: $(json_get "$work/plan.json" 'd.get("verification")')"
    [ "$(json_get "$work/plan.json" 'd["best"]["objects"][2]["mass"] > 0, "mass" in d["best"]["objects"][0]')" = \
      "True False" ] || fail "masses: $(json_get "$work/plan.json" 'd["best"]["objects"]')"
    # without --verify there is no verification
    expect 0 plan "$tower3" --seed 1 -q --json "$work/plain.json"
    [ "$(json_get "$work/plain.json" '"verification" in d')" = False ] || fail "verification without --verify"
    ;;
  *)
    fail "unknown case"
    ;;
esac
