# The harness shared by the CLI test scripts (sourced). Usage of a script: SCRIPT LGP SOURCE_DIR
# WORK_DIR CASE. Each case works in WORK_DIR/CASE and asserts exit codes, output text and the
# files left behind. A script may set `fixtures` (file names it creates in $work itself) before
# calling nothing_written.
set -u
lgp=$1
src=$2
case=$4
work=$3/$case
rm -rf "$work" && mkdir -p "$work" || exit 1
fixtures=()

fail() {
  echo "FAIL [$case]: $*"
  exit 1
}

# expect CODE ARGS...: runs $program (default: lgp) ARGS, keeps stdout and stderr in $work/out
# and $work/err. On an unexpected exit code a script's `unexpected_exit CODE` runs first (it may
# skip the case), then the case fails.
program=$lgp
unexpected_exit() { :; }
expect() {
  local want=$1
  shift
  "$program" "$@" >"$work/out" 2>"$work/err"
  local got=$?
  if [ "$got" -ne "$want" ]; then
    unexpected_exit "$got"
    fail "$(basename "$program") $* exited $got, expected $want; stderr: $(cat "$work/err")"
  fi
}

# nothing_written: no file but the captured output and the fixtures is left in $work (no output
# file, no temporary).
nothing_written() {
  local left allowed=(-e out -e err)
  local f
  for f in "${fixtures[@]}"; do allowed+=(-e "$f"); done
  left=$(cd "$work" && ls -A | grep -v -x "${allowed[@]}")
  [ -z "$left" ] || fail "after '$*' these files were left: $left"
}

contains() {  # contains FILE TEXT
  grep -q -F -- "$2" "$1" || fail "$(basename "$1") lacks '$2':"$'\n'"$(cat "$1")"
}

json_get() {  # json_get FILE PYTHON-EXPRESSION-ON-d
  python3 -c "import json,sys; d=json.load(open(sys.argv[1])); print($2)" "$1"
}
