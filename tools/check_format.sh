#!/usr/bin/env bash
# Checks that every tracked C++ file is formatted as .clang-format says (clang-format 14, Debian 12's
# clang-format package). Prints the files that differ and exits 1; exits 0 when all are formatted.
# Usage: bash tools/check_format.sh [CLANG_FORMAT]     (from anywhere inside the repository)
# To format: git ls-files '*.cpp' '*.hpp' '*.inc' | xargs clang-format -i
set -euo pipefail
cd "$(dirname "$0")/.."
clang_format=${1:-clang-format}
command -v "$clang_format" >/dev/null || { echo "check_format: $clang_format not found" >&2; exit 2; }
# Outside a git checkout (a source archive) every C++ file below the top counts.
if git rev-parse --is-inside-work-tree >/dev/null 2>&1; then
  mapfile -t files < <(git ls-files -- '*.cpp' '*.hpp' '*.inc')
else
  mapfile -t files < <(find . -path ./build -prune -o \( -name '*.cpp' -o -name '*.hpp' -o -name '*.inc' \) -print | sort)
fi
# One clang-format process per batch of files; --dry-run names each unformatted file in its messages
# ("FILE:LINE:COL: error: code should be clang-formatted").
mapfile -t bad < <(printf '%s\0' "${files[@]}" | xargs -0 -r -n 64 "$clang_format" --dry-run --Werror 2>&1 |
  sed -n 's/^\([^:]*\):[0-9]*:[0-9]*: error: code should be clang-formatted.*/\1/p' | sort -u)
if [ ${#bad[@]} -gt 0 ]; then
  echo "check_format: ${#bad[@]} of ${#files[@]} files are not formatted (clang-format -i FILE fixes each):" >&2
  printf '  %s\n' "${bad[@]}" >&2
  exit 1
fi
echo "check_format: ${#files[@]} files formatted"
