#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Checks that every C++ source file is formatted as .clang-format says (clang-format 14).
# Prints the files that are not; exits 1 if there is one. Fix with: clang-format -i <file>.
#   scripts/check-format.sh [source-dir]
set -euo pipefail
cd "${1:-$(dirname "$0")/..}"
if git rev-parse --is-inside-work-tree >/dev/null 2>&1; then
  mapfile -t files < <(git ls-files --cached --others --exclude-standard \
    '*.cpp' '*.h' '*.cxx' '*.hpp')
else
  mapfile -t files < <(find . -path ./build\* -prune -o -type f \
    \( -name '*.cpp' -o -name '*.h' -o -name '*.cxx' -o -name '*.hpp' \) -print | sed 's|^\./||')
fi
[ ${#files[@]} -gt 0 ] || { echo "check-format: no C++ files found" >&2; exit 1; }
bad=()
for f in "${files[@]}"; do
  [ -f "$f" ] || continue
  clang-format --dry-run --Werror "$f" >/dev/null 2>&1 || bad+=("$f")
done
for f in "${bad[@]}"; do echo "$f: not formatted as .clang-format says (clang-format -i $f)"; done
echo "check-format: ${#files[@]} files, ${#bad[@]} not formatted"
[ ${#bad[@]} -eq 0 ]
