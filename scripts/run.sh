#!/usr/bin/env bash
# The main job on the shipped default scene: plans it with `lgp plan` (guided search over action
# sequences, level-1 end-space optimization, then the keyframes and the robot's full path of the
# best plan: levels 2 and 3) and prints the plan; then opens the workbench
# on the same scene when a display exists ($DISPLAY or $WAYLAND_DISPLAY), and otherwise renders
# a headless workbench snapshot to build/workbench.png and prints where. Extra arguments go to
# `lgp plan`. LGP_NO_WORKBENCH=1 skips the workbench step.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh >/dev/null
build="${LGP_BUILD_DIR:-build}"
scene=assets/scenes/tower12.yaml
status=0
"$build/bin/lgp" plan "$scene" "$@" || status=$?
if [ "${LGP_NO_WORKBENCH:-0}" != 1 ] && [ -x "$build/bin/lgp-workbench" ]; then
  if [ -n "${DISPLAY:-}" ] || [ -n "${WAYLAND_DISPLAY:-}" ]; then
    echo "opening the workbench on $scene (F1: help, Ctrl+Q: quit)"
    "$build/bin/lgp-workbench" "$scene"
  else
    echo "no display: rendering a headless workbench snapshot instead"
    "$build/bin/lgp-workbench" --headless "$scene" --snapshot "$build/workbench.png"
    echo "workbench snapshot: $(pwd)/$build/workbench.png"
  fi
fi
exit "$status"
