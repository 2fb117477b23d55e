#!/usr/bin/env bash
# The main job on the shipped default scene. Until planning exists (issue 4) it validates the
# scene and prints its summary. Extra arguments go to `lgp check`.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh >/dev/null
exec "${LGP_BUILD_DIR:-build}/bin/lgp" check assets/scenes/tower12.yaml "$@"
