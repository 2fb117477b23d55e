#!/usr/bin/env bash
# Builds the engine's test suites and the `lgp` CLI tests with AddressSanitizer + UBSan in their
# own build directory and runs them through ctest; non-zero exit on any failure or sanitizer
# finding (ASan halts at the first error, UBSan is built with -fno-sanitize-recover).
#
#   scripts/sanitize.sh [ctest arguments...]     e.g. scripts/sanitize.sh -R 'Grounder'
#
# Environment: LGP_ASAN_BUILD_DIR (default build-asan), LGP_WERROR=1 (warnings are errors, as CI),
# LGP_JOBS (default: the number of cores). ASAN_OPTIONS / UBSAN_OPTIONS given by the caller are
# appended to the defaults below, so they win. docs/reliability.md has the timings.
set -euo pipefail
cd "$(dirname "$0")/.."

build_dir="${LGP_ASAN_BUILD_DIR:-build-asan}"
jobs="${LGP_JOBS:-$(nproc)}"
werror=OFF
[ "${LGP_WERROR:-0}" = 1 ] && werror=ON
launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)

# RelWithDebInfo (-O2 -g): optimized enough that the solver-heavy tests finish, with line
# numbers in every report. The UI is off (its tests need EGL, and llvmpipe is not instrumented);
# the CLI tests (tests/app) need only `lgp` and run instrumented too.
cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo "${launcher[@]}" \
  -DLGP_SANITIZE=address+undefined -DLGP_BUILD_UI=OFF -DLGP_WERROR="$werror" \
  -DLGP_TEST_MODULES="core;geom;kin;collision;scene;optim;komo;levels;logic;search;planner;io;physics;app" \
  >/dev/null
cmake --build "$build_dir" -j"$jobs"

export ASAN_OPTIONS="detect_leaks=1:halt_on_error=1:abort_on_error=0:print_stacktrace=1:\
check_initialization_order=1:strict_init_order=1:detect_odr_violation=2:\
strict_string_checks=1${ASAN_OPTIONS:+:$ASAN_OPTIONS}"
# Leaks of third-party code with the input that shows each (scripts/lsan.supp).
export LSAN_OPTIONS="suppressions=$PWD/scripts/lsan.supp${LSAN_OPTIONS:+:$LSAN_OPTIONS}"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1:report_error_type=1\
${UBSAN_OPTIONS:+:$UBSAN_OPTIONS}"
ctest --test-dir "$build_dir" --output-on-failure -j"$jobs" "$@"
