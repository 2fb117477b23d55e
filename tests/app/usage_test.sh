#!/usr/bin/env bash
# Usage errors of `lgp` and `lgp-workbench` (issue #14 items 3, 6, 7): every output path is checked
# before any work (a directory, a missing or unwritable directory, a device or FIFO: exit 2, the
# flag and the path named, nothing printed or written); an unknown subcommand is named with the
# known ones; a flag out of range or without effect in the chosen mode is refused, named.
# Usage: usage_test.sh LGP WORKBENCH SOURCE_DIR WORK_DIR CASE (WORKBENCH may be "" without the UI)
# (harness: cli_lib.sh)
wb=$2
set -- "$1" "${@:3}"
source "$(dirname "$0")/cli_lib.sh" "$@"
tower3=$src/assets/scenes/tower3.yaml
tower6=$src/assets/scenes/tower6.yaml
mkdir -p "$work/adir"
mkfifo "$work/fifo"
fixtures=(adir fifo)

# refused FLAG TEXT ARGS...: exit 2, stderr names FLAG and contains TEXT, nothing on stdout (no
# work was done: no summary, no table) and nothing written.
refused() {
  local flag=$1 text=$2
  shift 2
  expect 2 "$@"
  contains "$work/err" "'$flag': "
  contains "$work/err" "$text"
  [ ! -s "$work/out" ] || fail "'$*' printed before refusing: $(cat "$work/out")"
  nothing_written "$*"
}

# bad_outputs FLAG ARGS...: ARGS with FLAG set to each kind of path that cannot be written.
bad_outputs() {
  local flag=$1
  shift
  refused "$flag" "'$work/adir' is a directory" "$@" "$flag" "$work/adir"
  refused "$flag" "'$work/adir/' is a directory" "$@" "$flag" "$work/adir/"
  refused "$flag" "the directory '$work/missing' of '$work/missing/x.json' does not exist" \
    "$@" "$flag" "$work/missing/x.json"
  refused "$flag" "'/dev/null' exists and is not a regular file" "$@" "$flag" /dev/null
  refused "$flag" "'$work/fifo' exists and is not a regular file" "$@" "$flag" "$work/fifo"
  if [ "$(id -u)" -ne 0 ]; then  # root writes anywhere
    mkdir -p "$work/ro" && chmod a-w "$work/ro"
    fixtures+=(ro)
    refused "$flag" "the directory '$work/ro' of '$work/ro/x.json' is not writable" \
      "$@" "$flag" "$work/ro/x.json"
  fi
}

case $case in
  unknown_command)
    expect 2 frob
    contains "$work/err" "lgp: unknown command 'frob'; the commands are check, gen, bench, plan, verify"
    expect 2 bench frob
    contains "$work/err" \
      "lgp bench: unknown command 'frob'; the commands are nlp, endspace, rollout, quality, reach, path"
    expect 2 bench
    contains "$work/err" "A subcommand is required"
    expect 0 bench rollout --help  # a known chain still parses
    ;;

  output_paths)
    # Every flag of `lgp` that names an output file, each subcommand with a budget that would
    # run for a while: the refusal comes first.
    bad_outputs --json plan "$tower3" --rollouts 1000
    bad_outputs --output gen --objects 5 --domain "$src/assets/domains/tower.pddl"
    bad_outputs --json bench endspace --min-objects 5 --max-objects 5 --seeds 1
    bad_outputs --json bench rollout --min-objects 5 --max-objects 5 --seeds 1
    bad_outputs --json bench quality --objects 5 --seeds 1 --seconds 1
    bad_outputs --json bench path --min-objects 5 --max-objects 5 --seeds 1
    bad_outputs --json bench reach --repeat 1
    bad_outputs --json bench nlp --repeat 1
    expect 0 plan "$tower3" --seed 1 --levels 1 -q --json "$work/adir/plan.json"
    bad_outputs --json verify "$work/adir/plan.json"
    # an existing file is replaced, atomically
    expect 0 gen --objects 3 -o "$work/a.yaml" --domain "$src/assets/domains/tower.pddl"
    expect 0 gen --objects 3 --seed 2 -o "$work/a.yaml" --domain "$src/assets/domains/tower.pddl"
    contains "$work/out" "wrote $work/a.yaml"
    rm "$work/a.yaml"
    nothing_written "the scene written twice (no temporary left)"
    ;;

  plan_ignored_flags)
    # A flag that has no effect in the chosen mode or with the levels asked for.
    refused --rollout-stop "has no effect in the guided search (only with --mode mcts" \
      plan "$tower3" --rollout-stop 0.5
    refused --rollout-stop "has no effect in the random search" \
      plan "$tower3" --mode random --rollout-stop 0.5
    for f in "--patience 3" "--widening 2" "--stacking-epsilon 0.2"; do
      # shellcheck disable=SC2086
      refused "${f%% *}" "has no effect in the mcts search (only with --mode guided)" \
        plan "$tower3" --mode mcts $f
    done
    refused --exploration "has no effect in the random search" \
      plan "$tower3" --mode random --exploration 2
    refused --refine-top "has no effect with --levels 1" plan "$tower3" --levels 1 --refine-top 2
    refused --steps "has no effect without the trajectory problem in --problems" \
      bench nlp --problems hs --steps 100
    refused --dofs "has no effect without the trajectory problem in --problems" \
      bench nlp --problems hs --dofs 4
    refused --check "has no effect without guided in --modes" \
      bench quality --objects 5 --seeds 1 --modes mcts --check
    # the same flags in their own mode are taken
    expect 0 plan "$tower3" --mode mcts --rollout-stop 0.5 --exploration 2 --levels 1 -q
    expect 0 plan "$tower3" --patience 3 --widening 2 --stacking-epsilon 0.2 --refine-top 2 -q
    ;;

  workbench_output_paths)
    [ -n "$wb" ] || { echo "SKIP [$case]: lgp-workbench is not built"; exit 77; }
    program=$wb
    bad_outputs --snapshot --headless "$tower6" --rollouts 1000
    bad_outputs --video --headless "$tower6" --rollouts 1000
    touch "$work/afile"
    fixtures+=(afile)
    refused --frames "'$work/afile' exists and is not a directory" \
      --headless "$tower6" --rollouts 1000 --frames "$work/afile"
    refused --frames "the directory '$work/missing' of '$work/missing/frames' does not exist" \
      --headless "$tower6" --rollouts 1000 --frames "$work/missing/frames"
    refused --export "the directory '$work/missing' of '$work/missing/exports' does not exist" \
      --headless "$tower6" --snapshot "$work/x.png" --rollouts 1000 --export "$work/missing/exports"
    refused --export "'$work/afile' exists and is not a directory" \
      --headless "$tower6" --snapshot "$work/x.png" --rollouts 1000 --export "$work/afile"
    # the window checks its export directory before it looks for a display
    DISPLAY= WAYLAND_DISPLAY= refused --export \
      "the directory '$work/missing' of '$work/missing/exports' does not exist" \
      "$tower6" --export "$work/missing/exports"
    ;;

  workbench_ignored_flags)
    [ -n "$wb" ] || { echo "SKIP [$case]: lgp-workbench is not built"; exit 77; }
    program=$wb
    refused --bench-frames "a positive number of frames is expected, got -1" --bench-frames -1
    refused --bench-frames "a positive number of frames is expected, got 0" --bench-frames 0
    refused --objects "1..1000 objects expected, got 0" --bench-frames 5 --objects 0
    refused --objects "1..1000 objects expected, got 1001" --bench-frames 5 --objects 1001
    refused --objects "the scene '$tower6' given together" --bench-frames 5 --objects 3 "$tower6"
    refused --seed "only for --objects" --bench-frames 5 "$tower6" --seed 3
    for f in "--snapshot $work/x.png" "--rollouts 5" "--mode mcts" "--select 2" "--panel tree" \
             "--frame-count 4" "--frames $work/f" "--video $work/v.mp4" "--fps 10" \
             "--export $work" --run --play --timings "--time 1" --headless --no-bound-stop \
             "--camera top" --follow --trails --no-caption "--hold 2"; do
      # shellcheck disable=SC2086
      refused "${f%% *}" "has no effect with --bench-frames" --bench-frames 5 --objects 3 $f
    done
    refused --objects "only with --bench-frames" --headless "$tower6" --snapshot "$work/x.png" \
      --objects 3
    refused --full-redraw "only with --bench-frames" --headless "$tower6" \
      --snapshot "$work/x.png" --full-redraw
    for f in --run --play "--seconds 5"; do
      # shellcheck disable=SC2086
      refused "${f%% *}" "only in the window, not with --headless" --headless "$tower6" \
        --snapshot "$work/x.png" $f
    done
    refused --threads "has no effect with --headless" --headless "$tower6" \
      --snapshot "$work/x.png" --threads 2
    refused --fps "has no effect without --frames or --video" --headless "$tower6" \
      --snapshot "$work/x.png" --fps 10
    refused --time "has no effect without --snapshot" --headless "$tower6" \
      --frames "$work/f" --time 1
    refused --follow "has no effect without --frames or --video" --headless "$tower6" \
      --snapshot "$work/x.png" --follow
    refused --hold "has no effect without --video" --headless "$tower6" \
      --frames "$work/f" --hold 2
    refused --hold "seconds in 0..60 expected, got '61'" --headless "$tower6" \
      --video "$work/v.mp4" --hold 61
    refused --camera "the direction after ':' must be three-quarter, front, back, left, right or top, got 'below'" \
      --headless "$tower6" --snapshot "$work/x.png" --camera tower:below
    refused --camera "the elevation EL must be in -89..89 degrees" --headless "$tower6" \
      --snapshot "$work/x.png" --camera 0,90,2,0,0,0
    refused --trails "has no effect without the viewport" --headless "$tower6" \
      --snapshot "$work/x.png" --panel tree --trails
    for f in "--snapshot $work/x.png" "--time 1" "--frames $work/f" "--video $work/v.mp4" \
             "--fps 10" "--select 2" "--panel tree" --timings "--camera top" --follow --trails \
             --no-caption "--hold 1"; do
      # shellcheck disable=SC2086
      DISPLAY= WAYLAND_DISPLAY= refused "${f%% *}" "only with --headless" "$tower6" $f
    done
    DISPLAY= WAYLAND_DISPLAY= refused --frame-count "after N >= 1 frames, got 0" "$tower6" \
      --frame-count 0
    DISPLAY= WAYLAND_DISPLAY= refused --rollouts "a positive iteration budget" "$tower6" \
      --rollouts 0
    ;;

  *) fail "unknown case" ;;
esac
echo "ok [$case]"
