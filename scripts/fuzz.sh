#!/usr/bin/env bash
# Builds the libFuzzer targets (fuzz/, docs/fuzzing.md) with clang and runs each for a while on a
# scratch copy of its seed corpus (fuzz/corpus/<target>/; the repository is never written).
#
#   scripts/fuzz.sh [--seconds S] [--build-dir D] [--jobs J] [target...]
#
# S: seconds per target (default 60). D: the clang build directory (default build-fuzz).
# J: how many targets run at the same time (default 1). Targets: scene domain problem mesh plan urdf
# (default all). Exits 1 on any finding (crash, leak, timeout, out of memory, sanitizer report),
# leaving the input that caused it in D/fuzz/findings/<target>/ and naming it; exits 2 when clang
# or the libFuzzer runtime is missing. Installs nothing.
set -euo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)

seconds=60
build=build-fuzz
jobs=1
targets=()
while [[ $# -gt 0 ]]; do
  case "$1" in
    --seconds) seconds=${2:?--seconds needs a number}; shift 2 ;;
    --build-dir) build=${2:?--build-dir needs a directory}; shift 2 ;;
    --jobs) jobs=${2:?--jobs needs a number}; shift 2 ;;
    -h|--help) sed -n '2,12p' "$0"; exit 0 ;;
    -*) echo "fuzz.sh: unknown option '$1' (known: --seconds S, --build-dir D, --jobs J)" >&2; exit 2 ;;
    *) targets+=("$1"); shift ;;
  esac
done
[[ "$seconds" =~ ^[0-9]+$ && "$seconds" -gt 0 ]] || { echo "fuzz.sh: --seconds must be a positive integer, got '$seconds'" >&2; exit 2; }
[[ "$jobs" =~ ^[0-9]+$ && "$jobs" -gt 0 ]] || { echo "fuzz.sh: --jobs must be a positive integer, got '$jobs'" >&2; exit 2; }
all=(scene domain problem mesh plan urdf)
[[ ${#targets[@]} -gt 0 ]] || targets=("${all[@]}")
for t in "${targets[@]}"; do
  [[ " ${all[*]} " == *" $t "* ]] || { echo "fuzz.sh: unknown target '$t' (known: ${all[*]})" >&2; exit 2; }
done

# The toolchain: Debian's clang and its libFuzzer runtime, checked, never installed.
command -v clang++ >/dev/null && command -v clang >/dev/null || {
  echo "fuzz.sh: clang++ not found; install the Debian packages clang and libclang-rt-14-dev" >&2
  exit 2
}
probe=$(mktemp -d)
trap 'rm -rf "$probe"' EXIT
printf 'extern "C" int LLVMFuzzerTestOneInput(const char*, unsigned long) { return 0; }\n' >"$probe/p.cpp"
if ! clang++ -fsanitize=fuzzer,address,undefined "$probe/p.cpp" -o "$probe/p" 2>"$probe/err"; then
  echo "fuzz.sh: clang++ cannot link a libFuzzer target (-fsanitize=fuzzer,address,undefined):" >&2
  sed 's/^/  /' "$probe/err" | head -5 >&2
  echo "install the Debian package libclang-rt-14-dev (the fuzzer runtime libclang_rt.fuzzer)" >&2
  exit 2
fi

echo "== configure and build $build (clang, libFuzzer, ASan + UBSan)"
mkdir -p "$build"
CC=clang CXX=clang++ cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DLGP_BUILD_FUZZERS=ON -DLGP_BUILD_UI=OFF -DLGP_BUILD_TESTS=OFF >"$build/configure.log" 2>&1 || {
  cat "$build/configure.log" >&2
  exit 2
}
bins=()
for t in "${targets[@]}"; do bins+=("fuzz_$t"); done
cmake --build "$build" -j"$(nproc)" --target "${bins[@]}"

# Limits of one input: -max_len covers the largest seed (random100.yaml is 13 KB; the URDF
# target's panda_mobile.urdf is 26 KB, so that target gets 32 KB); 2 GB of memory and 10 s per
# input are far beyond what a valid input of that size needs.
max_len=16384
rss_mb=2048
timeout_s=10
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:allocator_may_return_null=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
# Leaks inside third-party libraries only, each documented in the file.
export LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$PWD/fuzz/lsan.supp:print_suppressions=0}

run_one() {
  local t=$1
  local work="$build/fuzz/work/$t" findings="$build/fuzz/findings/$t"
  rm -rf "$work"
  mkdir -p "$work/corpus" "$findings"
  cp "$root/fuzz/corpus/$t/"* "$work/corpus/"
  local start
  start=$(ls "$work/corpus" | wc -l)
  # Run in the scratch directory: the scene target resolves relative paths there.
  local rc=0 len=$max_len
  [[ $t == urdf ]] && len=32768
  (cd "$work" && "$root/$build/fuzz/fuzz_$t" -max_total_time="$seconds" -max_len=$len \
    -rss_limit_mb=$rss_mb -timeout=$timeout_s -print_final_stats=1 \
    -artifact_prefix="$root/$findings/" corpus) >"$work/log" 2>&1 || rc=$?
  local runs end
  runs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$work/log" | grep -o '[0-9]*$' || echo "?")
  end=$(ls "$work/corpus" | wc -l)
  if [[ $rc -ne 0 ]]; then
    echo "FINDING fuzz_$t (exit $rc): $(ls "$findings" | head -3 | sed "s|^|$findings/|" | tr '\n' ' ')"
    grep -m3 -E 'ERROR|SUMMARY|runtime error' "$work/log" | sed 's/^/  /'
    echo "  log: $work/log"
    return 1
  fi
  echo "ok fuzz_$t: ${seconds} s, $runs executions, corpus $start -> $end"
}

# What the seed scenes name relative to their directory (../domains/tower.pddl,
# ../meshes/cup.obj) exists beside the scratch directories, so the seeds reach the later checks.
mkdir -p "$build/fuzz/work"
cp -r assets/domains assets/meshes assets/robots "$build/fuzz/work/"
cp tests/data/meshes/* "$build/fuzz/work/meshes/"
# The URDF seeds name their meshes relative to the file (../meshes/) and by
# package://gripper_description/, which the reader looks for upwards from the scratch directory.
cp -r tests/data/urdf/gripper_description "$build/fuzz/work/"
cp tests/data/urdf/gripper_description/meshes/* "$build/fuzz/work/meshes/"

echo "== run ${targets[*]} for $seconds s each, $jobs at a time"
status=0
pids=()
names=()
for t in "${targets[@]}"; do
  run_one "$t" &
  pids+=($!)
  names+=("$t")
  if [[ ${#pids[@]} -ge $jobs ]]; then
    wait "${pids[0]}" || status=1
    pids=("${pids[@]:1}")
  fi
done
for p in "${pids[@]}"; do wait "$p" || status=1; done
[[ $status -eq 0 ]] && echo "fuzz.sh: no findings" || echo "fuzz.sh: findings above" >&2
exit $status
