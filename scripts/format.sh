#!/usr/bin/env bash
# clang-format (Debian's clang-format 14, .clang-format at the root: Google style, 100 columns)
# over every tracked C++ file.
#
#   scripts/format.sh           reformat the files in place
#   scripts/format.sh --check   change nothing; list the files that drift and exit 1 if any
#
# LGP_CLANG_FORMAT names another binary (default: clang-format-14, else clang-format). The tree
# has no vendored C++ files; a path under third_party/ would be left out.
set -euo pipefail
cd "$(dirname "$0")/.."

check=0
case "${1:-}" in
  "") ;;
  --check) check=1 ;;
  *) echo "usage: scripts/format.sh [--check]" >&2; exit 2 ;;
esac

tool="${LGP_CLANG_FORMAT:-}"
if [ -z "$tool" ]; then
  tool=clang-format-14
  command -v "$tool" >/dev/null || tool=clang-format
fi
command -v "$tool" >/dev/null || { echo "format: $tool not found (apt-get install clang-format)" >&2; exit 2; }

mapfile -t files < <(git ls-files '*.cpp' '*.hpp' '*.h' '*.cc' | grep -v '^third_party/' || true)
if [ "$check" = 0 ]; then
  printf '%s\0' "${files[@]}" | xargs -0 -r -n 50 "$tool" -i
  echo "format: ${#files[@]} files formatted with $("$tool" --version | head -1)"
  exit 0
fi

# One clang-format call per 50 files; --dry-run -Werror reports "FILE:LINE:COL: error: code
# should be clang-formatted" for each file that drifts (the first place only).
status=0
report=$(printf '%s\0' "${files[@]}" |
  xargs -0 -r -n 50 "$tool" --dry-run -Werror --ferror-limit=1 2>&1) || status=$?
mapfile -t drift < <(printf '%s\n' "$report" |
  sed -n 's/^\(.*\):[0-9]*:[0-9]*: error: code should be clang-formatted.*/\1/p' | sort -u)
if [ "$status" != 0 ] && [ ${#drift[@]} -eq 0 ]; then
  printf '%s\n' "$report" >&2
  echo "format: $tool failed (exit $status) without naming a drifting file" >&2
  exit 2
fi
if [ ${#drift[@]} -gt 0 ]; then
  echo "format: ${#drift[@]} of ${#files[@]} files drift from .clang-format (scripts/format.sh fixes them):" >&2
  printf '  %s\n' "${drift[@]}" >&2
  exit 1
fi
echo "format: ${#files[@]} files, none drifts"
