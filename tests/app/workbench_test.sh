#!/usr/bin/env bash
# CLI tests of `lgp-workbench`. Usage: workbench_test.sh WORKBENCH LGP SOURCE_DIR WORK_DIR CASE
# Each case works in WORK_DIR/CASE. Exit 77 (ctest SKIP_RETURN_CODE) when EGL or xvfb-run is
# missing here, with a message saying which.
# (harness: cli_lib.sh)
wb=$1
shift
source "$(dirname "$0")/cli_lib.sh" "$@"
tower6=$src/assets/scenes/tower6.yaml

skip() {
  echo "SKIP [$case]: $*"
  exit 77
}
# The lib's expect runs lgp-workbench; a case skips where no EGL context can be made.
program=$wb
unexpected_exit() {
  grep -q "EGL) unavailable" "$work/err" && skip "no EGL context here: $(cat "$work/err")"
  return 0
}

case $case in
  headless_snapshot_reproducible)
    # UCT without the stop at the bound keeps growing its tree; the default (guided) stops at
    # tower6's bound
    expect 0 --headless "$tower6" --snapshot "$work/a.png" --rollouts 60 --seed 3 --size 640x360 --mode mcts --no-bound-stop
    contains "$work/out" "wrote $work/a.png (640x360, 60 iterations"
    expect 0 --headless "$tower6" --snapshot "$work/b.png" --rollouts 60 --seed 3 --size 640x360 --mode mcts --no-bound-stop
    cmp -s "$work/a.png" "$work/b.png" || fail "the same flags gave different PNGs"
    [ "$(head -c 8 "$work/a.png" | od -An -c | tr -d ' ')" = '211PNG\r\n032\n' ] || fail "not a PNG"
    expect 0 --headless "$tower6" --snapshot "$work/c.png" --rollouts 60 --seed 4 --size 640x360 --mode mcts --no-bound-stop
    ! cmp -s "$work/a.png" "$work/c.png" || fail "another seed gave the same picture"
    ;;
  headless_panels_and_select)
    for p in viewport tree candidates; do
      expect 0 --headless "$tower6" --snapshot "$work/$p.png" --panel $p --size 320x240 --rollouts 20
    done
    expect 0 --headless "$tower6" --snapshot "$work/n.png" --select 3 --rollouts 20 --frame-count 5 --mode mcts --no-bound-stop
    contains "$work/out" "20 iterations, 21 nodes"
    # the default mode (guided) builds tower6's deepest tower (depth 5: r = 51.2) in its first
    # iteration and stops there, at the bound of the pieces
    expect 0 --headless "$tower6" --snapshot "$work/g.png" --rollouts 20
    contains "$work/out" "(1280x720, 1 iterations, 2 nodes, best r - f 51"
    expect 2 --headless "$tower6" --snapshot "$work/x.png" --mode greedy
    contains "$work/err" "'--mode': guided, mcts or random expected, got 'greedy'"
    ;;
  headless_bad_input)
    expect 2 --headless "$tower6" --snapshot "$work/x.png" --size 10x10
    contains "$work/err" "'--size'"
    expect 2 --headless "$tower6" --snapshot "$work/x.png" --size big
    contains "$work/err" "WxH expected"
    expect 2 --headless "$tower6" --snapshot "$work/x.png" --select first
    contains "$work/err" "'--select'"
    expect 2 --headless "$tower6" --snapshot "$work/x.png" --select 999 --rollouts 5
    contains "$work/err" "node 999 does not exist"
    expect 2 --headless "$tower6" --snapshot "$work/x.png" --panel trees
    contains "$work/err" "'--panel'"
    expect 2 --headless "$tower6" --snapshot "$work/x.png" --seed -3
    contains "$work/err" "'--seed'"
    # --seconds is the window's time budget: refused headless, and checked before any window.
    expect 2 --headless "$tower6" --snapshot "$work/x.png" --seconds 5
    contains "$work/err" "'--seconds'"
    DISPLAY= WAYLAND_DISPLAY= expect 2 "$tower6" --seconds -1
    contains "$work/err" "a finite number > 0"
    expect 2 --headless "$tower6" --snapshot "$work/x.png" --rollouts -1
    contains "$work/err" "'--rollouts'"
    expect 2 --headless "$tower6"
    contains "$work/err" "--headless needs --snapshot"
    expect 2 --headless "$tower6" --snapshot "$work/missing/x.png"
    contains "$work/err" "'--snapshot': the directory '$work/missing' of '$work/missing/x.png' does not exist"
    expect 2 --headless "$work/nothere.yaml" --snapshot "$work/x.png"
    contains "$work/err" "nothere.yaml"
    printf 'name: bad\nobjects: [1\n' >"$work/bad.yaml"
    expect 2 --headless "$work/bad.yaml" --snapshot "$work/x.png"
    contains "$work/err" "bad.yaml:"
    rm "$work/bad.yaml"
    nothing_written "bad input"
    ;;
  headless_time)
    # --time T draws the best candidate's path at T seconds after the search and the refinement:
    # the same flags give the same bytes, another time another picture, past the end its end
    # (with a note); bad values and a run without any candidate exit 2 and write nothing.
    opts=(--rollouts 50 --seed 1 --mode mcts --no-bound-stop --size 480x320 --panel viewport)
    expect 0 --headless "$tower6" --snapshot "$work/t2a.png" "${opts[@]}" --time 2
    expect 0 --headless "$tower6" --snapshot "$work/t2b.png" "${opts[@]}" --time 2
    cmp -s "$work/t2a.png" "$work/t2b.png" || fail "--time 2 twice gave different PNGs"
    expect 0 --headless "$tower6" --snapshot "$work/t0.png" "${opts[@]}" --time 0
    ! cmp -s "$work/t0.png" "$work/t2a.png" || fail "--time 0 and --time 2 gave the same picture"
    expect 0 --headless "$tower6" --snapshot "$work/end.png" "${opts[@]}" --time 1000
    contains "$work/err" "--time 1000 is past the end of the clip"
    rm "$work"/*.png
    for bad in -1 nan inf 1e999 abc 2s; do
      expect 2 --headless "$tower6" --snapshot "$work/x.png" "${opts[@]}" --time "$bad"
      contains "$work/err" "'--time': a time in seconds (a finite number >= 0) is expected"
    done
    expect 2 --headless "$tower6" --snapshot "$work/x.png" --rollouts 0 --time 1
    contains "$work/err" "'--time': there is no candidate to animate"
    expect 2 "$tower6" --time 1
    contains "$work/err" "'--time': only with --headless"
    nothing_written "bad --time"
    ;;
  no_display_suggests_headless)
    env -u DISPLAY -u WAYLAND_DISPLAY "$wb" "$tower6" >"$work/out" 2>"$work/err"
    [ $? -eq 2 ] || fail "expected exit 2 without a display"
    contains "$work/err" "no display"
    contains "$work/err" "--headless"
    nothing_written "no display"
    ;;
  export_runs_in_lgp_plan)
    # What the GUI saves, the CLI runs: the exported scene carries the options in effect.
    expect 0 --headless "$tower6" --snapshot "$work/s.png" --rollouts 40 --seed 7 --export "$work"
    contains "$work/out" "wrote $work/tower6-scene.yaml"
    "$lgp" plan "$work/tower6-scene.yaml" -q --json "$work/cli.json" >"$work/plan.out" 2>&1 ||
      fail "lgp plan of the exported scene failed: $(cat "$work/plan.out")"
    # The scene's rollouts are the iterations the workbench ran (its budget was 40; the default
    # search stops at tower6's bound before), and the printed command reruns the same search.
    [ "$(json_get "$work/cli.json" 'd["options"]["rollouts"], d["seed"], d["options"]["threads"]')" = \
      "$(json_get "$work/tower6-plan.json" 'd["search"]["iterations"]') 7 1" ] ||
      fail "exported options not used: $(json_get "$work/cli.json" 'd["options"]')"
    contains "$work/out" "rerun it: lgp plan $work/tower6-scene.yaml"
    mkdir -p "$work/mcts"
    expect 0 --headless "$tower6" --snapshot "$work/m.png" --rollouts 25 --seed 7 --mode mcts \
      --no-bound-stop --export "$work/mcts"
    contains "$work/out" "rerun it: lgp plan $work/mcts/tower6-scene.yaml --mode mcts --no-bound-stop"
    command=$(sed -n 's/^rerun it: lgp //p' "$work/out")
    # shellcheck disable=SC2086
    "$lgp" $command -q --json "$work/mcts.json" >"$work/plan.out" 2>&1 ||
      fail "the printed command failed: $(cat "$work/plan.out")"
    [ "$(json_get "$work/mcts.json" 'd["search"]["iterations"], d["best"]["actions"]')" = \
      "$(json_get "$work/mcts/tower6-plan.json" 'd["search"]["iterations"], d["best"]["actions"]')" ] ||
      fail "the printed command ran another search than the workbench"
    [ "$(json_get "$work/cli.json" 'd["search"]["iterations"]')" = \
      "$(json_get "$work/tower6-plan.json" 'd["search"]["iterations"]')" ] ||
      fail "the CLI ran another number of iterations than the workbench"
    [ "$(json_get "$work/cli.json" 'd["best"]["actions"]')" = \
      "$(json_get "$work/tower6-plan.json" 'd["best"]["actions"]')" ] ||
      fail "the CLI found another plan than the workbench"
    [ "$(json_get "$work/tower6-tree.json" 'd["format"], len(d["nodes"])')" = \
      "lgp-snapshot $(json_get "$work/tower6-plan.json" 'd["search"]["nodes"]')" ] || fail "tree JSON"
    ;;
  xvfb_window)
    command -v xvfb-run >/dev/null || skip "xvfb-run is not installed (apt-get install xvfb xauth)"
    xvfb-run -a -s "-screen 0 1280x720x24" "$wb" "$tower6" --frame-count 5 --export "$work" \
      >"$work/out" 2>"$work/err" || fail "the window run failed: $(cat "$work/err")"
    contains "$work/out" "closed after 5 frames"
    # --frame-count with --export exports the last frame through the window's own read-back.
    [ -s "$work/tower6-screenshot.png" ] || fail "no screenshot of the window"
    python3 - "$work/tower6-screenshot.png" <<'PY' || fail "the window screenshot is blank or mis-sized"
import struct, sys, zlib
data = open(sys.argv[1], "rb").read()
w, h = struct.unpack(">II", data[16:24])
assert (w, h) == (1280, 720), (w, h)
chunks, i = b"", 8
while i < len(data):
    n, = struct.unpack(">I", data[i:i + 4]); t = data[i + 4:i + 8]
    if t == b"IDAT": chunks += data[i + 8:i + 8 + n]
    i += 12 + n
raw = zlib.decompress(chunks)
assert len(set(raw[::97])) > 20, "too few distinct bytes: blank"
PY
    "$lgp" check "$work/tower6-scene.yaml" >/dev/null || fail "the exported scene does not check"
    # Closing the window while the search runs stops it cleanly (exit 0, the thread joined).
    xvfb-run -a -s "-screen 0 1280x720x24" "$wb" "$src/assets/scenes/tower12.yaml" --run \
      --rollouts 1000000 --frame-count 20 >"$work/out2" 2>"$work/err2" ||
      fail "closing during a search failed: $(cat "$work/err2")"
    contains "$work/err2" "stopping the search"
    contains "$work/out2" "closed after 20 frames"
    # Playing a trajectory: --play starts the best candidate's path as soon as the refinement
    # (levels 2 and 3 beside the search) gives it. With xdotool: a drag on the timeline's scrub
    # bar (1280x720 layout: from its left end to x = 590 of 289..888, at y = 466) pauses it near
    # the middle, and Ctrl+Q closes; the close line says where the playback was.
    if command -v xdotool >/dev/null; then
      cat >"$work/play.sh" <<EOF
"$wb" "$tower6" --run --rollouts 50 --play --frame-count 1000000 >"$work/out3" 2>"$work/err3" &
pid=\$!
# The visible window (GLFW may make others), focused: without a window manager the keys go to
# the window under focus.
wid=\$(timeout 30 xdotool search --sync --onlyvisible --name "LGP Workbench" | head -1)
[ -n "\$wid" ] || { kill \$pid; exit 1; }
xdotool windowfocus --sync \$wid
sleep 10
xdotool mousemove 292 466 mousedown 1 sleep 0.3 mousemove 450 466 sleep 0.3 mousemove 590 466 \\
  sleep 0.5 mouseup 1
sleep 1
xdotool key ctrl+q
# Should the key not arrive, the window must not outlive the test.
for i in \$(seq 1 50); do kill -0 \$pid 2>/dev/null || break; sleep 0.2; done
kill \$pid 2>/dev/null
wait \$pid
EOF
      xvfb-run -a -s "-screen 0 1280x720x24" bash "$work/play.sh" ||
        fail "the playing window failed: $(cat "$work/err3")"
      contains "$work/out3" "playback at"
      # Quick taps (xdotool key: press and release with no frame between them): ten S taps are
      # ten steps, and the Ctrl+Q tap closes the window (input_queue.hpp). 120 ms apart: GLFW
      # takes a release and a press of one key within 20 ms (X server time, which a loaded
      # server may bunch) for auto-repeat. MCTS without the bound stop, so that no step finds
      # the search finished.
      cat >"$work/taps.sh" <<EOF
"$wb" "$tower6" --mode mcts --no-bound-stop --frame-count 1000000 >"$work/out4" 2>"$work/err4" &
pid=\$!
wid=\$(timeout 30 xdotool search --sync --onlyvisible --name "LGP Workbench" | head -1)
[ -n "\$wid" ] || { kill \$pid; exit 1; }
xdotool windowfocus --sync \$wid
sleep 3
xdotool key --delay 120 s s s s s s s s s s
sleep 4
xdotool key ctrl+q
for i in \$(seq 1 50); do kill -0 \$pid 2>/dev/null || break; sleep 0.2; done
kill \$pid 2>/dev/null && echo "the window outlived Ctrl+Q" >&2
wait \$pid
EOF
      xvfb-run -a -s "-screen 0 1280x720x24" bash "$work/taps.sh" ||
        fail "the tapped window failed: $(cat "$work/err4")"
      contains "$work/out4" "frames, 10 iterations"
      python3 - "$work/out3" <<'PY' || fail "the scrub did not move the playback: $(cat "$work/out3")"
import re, sys
m = re.search(r"playback at ([0-9.]+) s of ([0-9.]+) s \(path \(level 3\)\)", open(sys.argv[1]).read())
t, d = float(m.group(1)), float(m.group(2))
assert d > 1 and 0.35 * d < t < 0.65 * d, (t, d)
PY
    else
      # No xdotool: the frames alone, playing.
      xvfb-run -a -s "-screen 0 1280x720x24" "$wb" "$tower6" --run --rollouts 50 --play \
        --frame-count 400 >"$work/out3" 2>"$work/err3" ||
        fail "the playing window failed: $(cat "$work/err3")"
      contains "$work/out3" "playback at"
      ! grep -q "playback at 0.00 s" "$work/out3" || fail "the playback did not move"
    fi
    ;;
  *)
    fail "unknown case"
    ;;
esac
echo "PASS [$case]"
