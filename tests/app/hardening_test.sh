#!/usr/bin/env bash
# Issue #22 (hardening II), one case per protection: a full disk never replaces an old file, a
# signal leaves no temporary file and lgp plan keeps its best plan, the plan reader refuses
# documents beyond its limits or with numbers it cannot represent (the field named, exit 2), the
# range policy of scenes and plans, a plan without actions reads back, empty and odd flag values.
# Usage: hardening_test.sh LGP WORKBENCH SOURCE_DIR WORK_DIR CASE (WORKBENCH may be "")
# (harness: cli_lib.sh)
wb=$2
set -- "$1" "${@:3}"
source "$(dirname "$0")/cli_lib.sh" "$@"
tower3=$src/assets/scenes/tower3.yaml
random100=$src/assets/scenes/random100.yaml
domain=$src/assets/domains/tower.pddl

# no_debris: no temporary file of a writer is left in $work.
no_debris() {
  local left
  left=$(cd "$work" && ls -A | grep -E '\.tmp(\.[0-9]+)?$' || true)
  [ -z "$left" ] || fail "temporary files left: $left"
}

# limited CODE ARGS...: `expect` with files limited to 8 KB (a full disk: writes past it fail
# with EFBIG; SIGXFSZ ignored, as a full disk sends none).
limited() {
  local want=$1
  shift
  (ulimit -f 8 && trap '' XFSZ && "$program" "$@") >"$work/out" 2>"$work/err"
  local got=$?
  [ "$got" -eq "$want" ] || fail "$(basename "$program") $* (8 KB files) exited $got, expected $want; stderr: $(cat "$work/err")"
}

# A valid plan of tower3 with its level-3 path (120 slices), read by every reader case.
plan3() {
  "$lgp" plan "$tower3" -q --json "$work/p.json" >/dev/null 2>&1 || fail "lgp plan tower3 failed"
}

# refusedplan NAME FIELD TEXT: lgp verify $work/NAME exits 2 naming FIELD (or its start) with
# TEXT, and nothing is written.
refusedplan() {
  expect 2 verify "$work/$1" --json "$work/v.json"
  contains "$work/err" "'$2"
  contains "$work/err" "$3"
  [ ! -e "$work/v.json" ] || fail "verify wrote $work/v.json for a refused plan"
}

case $case in
  full_disk_keeps_old_files)
    # lgp plan --json and lgp gen -o on a disk that fills up: exit 2, "write failed", the old
    # file untouched, no temporary file.
    echo old >"$work/old.json"
    limited 2 plan "$tower3" -q --json "$work/old.json"
    contains "$work/err" "old.json: 'output': write failed: File too large"
    [ "$(cat "$work/old.json")" = old ] || fail "the old plan was replaced"
    echo old >"$work/old.yaml"
    limited 2 gen --objects 200 --seed 1 -o "$work/old.yaml" --domain "$domain"
    contains "$work/err" "write failed"
    [ "$(cat "$work/old.yaml")" = old ] || fail "the old scene was replaced"
    no_debris
    ;;
  workbench_full_disk_keeps_old_files)
    program=$wb
    skip() {
      echo "SKIP [$case]: $*"
      exit 77
    }
    "$wb" --headless "$tower3" --snapshot "$work/probe.png" --size 64x48 --rollouts 1 \
      >/dev/null 2>"$work/err" || { grep -q "EGL) unavailable" "$work/err" && skip "no EGL"; }
    echo old >"$work/old.png"
    limited 2 --headless "$tower3" --snapshot "$work/old.png" --size 320x240 --rollouts 5
    contains "$work/err" "old.png: 'output': write failed: File too large"
    [ "$(cat "$work/old.png")" = old ] || fail "the old snapshot was replaced"
    # Frames: the first that does not fit stops the run with exit 2; no empty frame is left.
    limited 2 --headless "$tower3" --frames "$work/frames" --size 320x240 --fps 2 --rollouts 5
    contains "$work/err" "write failed: File too large"
    [ -z "$(find "$work/frames" -type f -size 0)" ] || fail "empty frames left"
    # A video: exit 2 (an output error), no temporary file.
    limited 2 --headless "$tower3" --video "$work/v.mp4" --size 320x240 --fps 2 --rollouts 5
    contains "$work/err" "v.mp4: 'output': video: "
    [ ! -e "$work/v.mp4" ] || fail "a partial video was left"
    no_debris
    ;;
  workbench_relative_export)
    # --export into a relative directory (not "."): the scene names its copied domain relative
    # to itself, and lgp plan runs it from anywhere.
    program=$wb
    mkdir -p "$work/wb/exp1"
    cd "$work" || fail "no work directory"
    "$wb" --headless "$tower3" --export wb/exp1 --snapshot wb/s.png --rollouts 5 \
      >"$work/out" 2>"$work/err"
    got=$?
    if [ $got -ne 0 ]; then
      grep -q "EGL) unavailable" "$work/err" && { echo "SKIP [$case]: no EGL"; exit 77; }
      fail "export exited $got: $(cat "$work/err")"
    fi
    contains "$work/out" "wrote wb/exp1/tower3-scene.yaml"
    contains "$work/wb/exp1/tower3-scene.yaml" "domain: tower3-tower.pddl"
    cd / || fail "cd /"
    "$lgp" plan "$work/wb/exp1/tower3-scene.yaml" --levels 1 -q >"$work/out" 2>"$work/err" ||
      fail "the exported scene does not plan: $(cat "$work/err")"
    ;;
  workbench_signal_leaves_no_temporary)
    # SIGINT while the video is being encoded: exit 130, no OUT.mp4.tmp (nor a partial OUT.mp4).
    "$wb" --headless "$src/assets/scenes/tower12.yaml" --video "$work/v.mp4" --size 640x480 \
      --fps 60 >"$work/out" 2>"$work/err" &
    pid=$!
    for _ in $(seq 100); do
      [ -e "$work/v.mp4.tmp" ] && break
      kill -0 $pid 2>/dev/null || break
      sleep 0.2
    done
    if [ ! -e "$work/v.mp4.tmp" ]; then
      wait $pid
      grep -q "EGL) unavailable" "$work/err" && { echo "SKIP [$case]: no EGL"; exit 77; }
      fail "the video was never being written: $(cat "$work/err")"
    fi
    kill -INT $pid
    wait $pid
    got=$?
    [ "$got" -eq 130 ] || fail "SIGINT: exit $got, expected 130; stderr: $(cat "$work/err")"
    [ ! -e "$work/v.mp4" ] || fail "a partial video was left"
    no_debris
    ;;
  signal_stops_plan_and_keeps_the_best)
    # The first SIGINT stops the search: the best plan so far is written, with search.stop
    # "interrupted", and lgp plan exits 130 (SIGTERM: 143). Two signals exit at once. No
    # temporary file either way. (The plans are not simulated: 100 objects take a minute.)
    long=(plan "$random100" --levels 1 --no-bound-stop --rollouts 1000000 --seconds 120 -q)
    for sig in INT TERM; do
      "$lgp" "${long[@]}" --json "$work/$sig.json" >"$work/out" 2>"$work/err" &
      pid=$!
      sleep 2
      kill -$sig $pid
      wait $pid
      got=$?
      want=$([ $sig = INT ] && echo 130 || echo 143)
      [ "$got" -eq "$want" ] || fail "SIG$sig: exit $got, expected $want; stderr: $(cat "$work/err")"
      contains "$work/err" "lgp plan: SIG$sig: the search was interrupted; the best plan so far is in $work/$sig.json"
      [ "$(json_get "$work/$sig.json" 'd["search"]["stop"], d["search"]["interrupted_by"], d["best_index"]')" = \
        "interrupted SIG$sig 0" ] || fail "SIG$sig: $(json_get "$work/$sig.json" 'd["search"]')"
    done
    "$lgp" "${long[@]}" --json "$work/twice.json" >"$work/out" 2>"$work/err" &
    pid=$!
    sleep 2
    kill -INT $pid
    kill -INT $pid
    wait $pid
    got=$?
    [ "$got" -eq 130 ] || fail "two SIGINTs: exit $got, expected 130"
    no_debris
    ;;
  plan_reader_limits_and_numbers)
    plan3
    python3 - "$work" <<'EOF'
import json, sys
w = sys.argv[1]
text = open(w + "/p.json").read()
d = json.loads(text)
def put(name, s):
    open(w + "/" + name, "w").write(s)
# Nesting: the document is 1 deep, "extra" adds n - 1 more: 32 is the limit, 33 one past it.
for n in (32, 33):
    put("deep%d.json" % n, text.rstrip()[:-1] + ', "extra": ' + "[" * (n - 1) + "]" * (n - 1) + "}")
put("dup.json", text.rstrip()[:-1] + ', "version": 2}')
put("huge.json", text.replace('"version": 2', '"version": 1e999', 1))
put("digits.json", text.replace('"version": 2', '"version": ' + "9" * 400, 1))
put("wide.json", text.replace('"version": 2', '"version": 4294967298', 1))
e = json.loads(text); e["best"]["trajectory"]["phases"][0]["held_body"] = 2**32 + 2
put("held.json", json.dumps(e))
e = json.loads(text); e["best"]["objects"][3]["mass"] = 1e308
put("mass.json", json.dumps(e))
e = json.loads(text)
k = next(i for i, o in enumerate(e["best"]["objects"]) if o["shape"]["type"] == "cylinder")
e["best"]["objects"][k]["shape"]["radius"] = 1e-100
put("tiny.json", json.dumps(e))
open(w + "/cyl.txt", "w").write(str(k))
e = json.loads(text); e["best"]["objects"][1]["name"] = "\x1b[31mred\x1b[0m"
put("escape.json", json.dumps(e))
e = json.loads(text); e["best"]["objects"][1]["name"] = "n" * 10000000
put("long.json", json.dumps(e))
EOF
    expect 0 verify "$work/deep32.json"
    refusedplan deep33.json "extra[0][0][0]" "the JSON is nested more than 32 deep"
    refusedplan dup.json version 'the key "version" appears twice in this object'
    refusedplan huge.json version "a number beyond the range of a double"
    refusedplan digits.json version "a number beyond the range of a double"
    refusedplan wide.json version "expected 1 or 2"
    refusedplan held.json best.trajectory.phases[0].held_body "expected an integer between -2147483648 and 2147483647, got 4294967298"
    refusedplan mass.json "best.objects[3].mass" "the mass must be between 1e-06 and 1e+06 kg, got 1e+308"
    refusedplan tiny.json "best.objects[$(cat "$work/cyl.txt")].shape.radius" "the radius must be between 0.0001 and 1000 m, got 1e-100"
    # Names reach terminals: no control character, no 10 MB echo.
    refusedplan escape.json "best.objects[1].name" "a name with a control character: '\\x1b[31mred"
    refusedplan long.json "best.objects[1].name" "a name of 10000000 characters; the limit is 128"
    [ "$(wc -c <"$work/err")" -lt 400 ] || fail "a long message: $(head -c 400 "$work/err")"
    # Not regular files, and a file past the size limit (sparse: no disk used): refused before
    # reading, never a hang.
    mkfifo "$work/fifo"
    timeout 20 "$lgp" verify "$work/fifo" >"$work/out" 2>"$work/err"
    [ $? -eq 2 ] || fail "verify FIFO: $(cat "$work/err")"
    contains "$work/err" "the plan file is a FIFO (named pipe), not a regular file"
    timeout 20 "$lgp" verify /dev/zero >"$work/out" 2>"$work/err"
    [ $? -eq 2 ] || fail "verify /dev/zero: $(cat "$work/err")"
    contains "$work/err" "the plan file is a character device"
    truncate -s 257M "$work/big.json"
    expect 2 verify "$work/big.json"
    contains "$work/err" "the file is 257 MB; the limit is 256 MB"
    ;;
  scene_magnitudes)
    # The range policy (core/magnitudes.hpp) in scenes: refused with the line and field, where
    # a cylinder of radius 1e-100 crashed Bullet and an end effector at 1e308 gave null
    # violations.
    sed -e '0,/radius: [0-9.]*/s//radius: 1e-100/' -e "s#^domain: .*#domain: $domain#" "$tower3" >"$work/tiny.yaml"
    expect 2 check "$work/tiny.yaml"
    contains "$work/err" "tiny.yaml:25:13: 'objects[0].radius': the radius must be between 0.0001 and 1000 m, got 1e-100"
    sed -e 's/^  links:/  end_effector: {link: hand, point: [1e308, 0, -0.17]}\n  links:/' \
      -e "s#^domain: .*#domain: $domain#" "$tower3" >"$work/ee.yaml"
    expect 2 check "$work/ee.yaml"
    contains "$work/err" "'robot.end_effector.point[0]': a coordinate must be between -10000 and 10000 m, got 1e+308"
    sed -e '0,/kind: cylinder/s//kind: cylinder\n    density: 1e300/' -e "s#^domain: .*#domain: $domain#" "$tower3" >"$work/dense.yaml"
    expect 2 check "$work/dense.yaml"
    contains "$work/err" "'objects[0].density': the density must be between 0.001 and 100000 kg/m^3, got 1e+300"
    ;;
  plan_without_actions_reads_back)
    # Two pieces that no action stacks higher than they stand: the best plan has no actions,
    # hence no motion: no trajectory, and lgp verify reads it (it refused dt = 0).
    expect 0 gen --objects 2 --cylinders 0 --seed 1 -o "$work/two.yaml" --domain "$domain"
    expect 0 plan "$work/two.yaml" --json "$work/two.json"
    [ "$(json_get "$work/two.json" 'len(d["best"]["actions"]), "trajectory" in d["best"]')" = "0 False" ] ||
      fail "the actionless plan: $(json_get "$work/two.json" 'd["best"]')"
    expect 0 verify "$work/two.json"
    ;;
  gen_failure_cites_no_unwritten_file)
    # A generated scene that fails its check (a cup mesh that is no mesh) is cited as the
    # generated text, not as the output file it never wrote.
    echo "not a mesh" >"$work/bad.obj"
    expect 2 gen --objects 5 --cup --cup-mesh "$work/bad.obj" -o "$work/g.yaml" --domain "$domain"
    contains "$work/err" "the generated scene fails its check at its line"
    contains "$work/err" "nothing was written to '$work/g.yaml'"
    ! grep -q -F "$work/g.yaml:" "$work/err" || fail "cites the unwritten file: $(cat "$work/err")"
    [ ! -e "$work/g.yaml" ] || fail "g.yaml was written"
    ;;
  empty_and_odd_flag_values)
    # An empty value is refused, never read as absent; CLI11's own errors carry the prefix.
    expect 2 plan "$tower3" --json ""
    contains "$work/err" "lgp: error: '--json': an empty value was given"
    expect 2 gen --objects 3 --name "" -o "$work/x.yaml"
    contains "$work/err" "'--name': an empty value was given"
    expect 2 plan
    contains "$work/err" "lgp: error: scene is required (try --help)"
    expect 2 verify "$work/none.json" --candidate -1
    contains "$work/err" "a candidate index K >= 0 is expected, got -1"
    [ "$(wc -c <"$work/err")" -lt 200 ] || fail "a long message: $(cat "$work/err")"
    expect 2 plan "$tower3" --repairs ""
    contains "$work/err" "'--repairs': an empty value was given"
    if [ -n "$wb" ]; then
      program=$wb
      expect 2 --headless "$tower3" --snapshot "$work/s.png" --time ""
      contains "$work/err" "'--time': an empty value was given"
      for t in 0x10 " 5" "5 " inf; do
        expect 2 --headless "$tower3" --snapshot "$work/s.png" --time "$t"
        contains "$work/err" "'--time': a time in seconds (a finite number >= 0) is expected, got '$t'"
      done
      for v in v.avi v.png v; do
        expect 2 --headless "$tower3" --video "$work/$v"
        contains "$work/err" "'--video': '$work/$v': an .mp4 file name is expected"
      done
      expect 2 --size 10
      contains "$work/err" "lgp-workbench: error: "
    fi
    nothing_written
    ;;
  *)
    fail "unknown case $case"
    ;;
esac
echo "PASS [$case]"
