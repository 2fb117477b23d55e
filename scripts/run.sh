#!/usr/bin/env bash
# The main job on the shipped default scene: plans it (MCTS over action sequences, level-1
# end-space optimization) and prints the best plan. Extra arguments go to `lgp plan`.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh >/dev/null
exec "${LGP_BUILD_DIR:-build}/bin/lgp" plan assets/scenes/tower12.yaml "$@"
