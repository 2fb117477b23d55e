#!/usr/bin/env bash
# Builds the search, planner, komo and io test suites with ThreadSanitizer in their own build
# directory and runs them (what docs/search.md and docs/komo.md promise); non-zero exit on any
# failure or race report.
#
#   scripts/tsan.sh [--ui] [ctest arguments...]
#
# --ui also builds the renderer and panels and runs workbench_test with llvmpipe's rasterizer
# threads off (LP_NUM_THREADS=0: the uninstrumented driver's own threads are not ours,
# docs/workbench.md). Environment: LGP_TSAN_BUILD_DIR (default build-tsan), LGP_WERROR=1,
# LGP_JOBS (default: the number of cores); TSAN_OPTIONS given by the caller win over the
# defaults below.
set -euo pipefail
cd "$(dirname "$0")/.."

ui=OFF
modules="search;planner;komo;io"
if [ "${1:-}" = --ui ]; then
  ui=ON
  modules="$modules;ui"
  shift
fi
build_dir="${LGP_TSAN_BUILD_DIR:-build-tsan}"
jobs="${LGP_JOBS:-$(nproc)}"
werror=OFF
[ "${LGP_WERROR:-0}" = 1 ] && werror=ON
launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)

cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo "${launcher[@]}" \
  -DLGP_SANITIZE=thread -DLGP_BUILD_UI="$ui" -DLGP_WERROR="$werror" \
  -DLGP_TEST_MODULES="$modules" >/dev/null
targets=(search_test search_alone_test planner_test komo_test io_test)
not_built=()
if [ "$ui" = ON ]; then
  # workbench_test only: the renderer's other suites have no threads of their own.
  targets+=(workbench_test)
  not_built=(-E '^(render_test|video_test|panels_test)_NOT_BUILT$')
fi
cmake --build "$build_dir" -j"$jobs" --target "${targets[@]}"

export TSAN_OPTIONS="halt_on_error=1:second_deadlock_stack=1:history_size=4\
${TSAN_OPTIONS:+:$TSAN_OPTIONS}"
export LP_NUM_THREADS=0
# ThreadSanitizer needs the compact address layout; setarch -R (no randomization) gives it
# under kernels whose mmap randomization is too wide for GCC 12's TSan runtime.
wrap=()
command -v setarch >/dev/null && setarch "$(uname -m)" -R true 2>/dev/null && wrap=(setarch "$(uname -m)" -R)
"${wrap[@]}" ctest --test-dir "$build_dir" --output-on-failure -j"$jobs" "${not_built[@]}" "$@"
