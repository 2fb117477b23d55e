#!/usr/bin/env bash
# Builds everything and runs the whole test suite through ctest; non-zero exit on any failure.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
ctest --test-dir "${LGP_BUILD_DIR:-build}" --output-on-failure -j"$(nproc)"
