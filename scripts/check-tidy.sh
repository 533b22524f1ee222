#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Runs clang-tidy (the checks in .clang-tidy, warnings as errors) on libsketch's sources with
# the compile commands of a configured build. Exits 1 on any warning.
#   scripts/check-tidy.sh <build-dir> [source-dir]
set -euo pipefail
build=$(cd "${1:?usage: check-tidy.sh <build-dir> [source-dir]}" && pwd)
cd "${2:-$(dirname "$0")/..}"
[ -f "$build/compile_commands.json" ] || {
  echo "check-tidy: $build/compile_commands.json missing (configure the build first)" >&2
  exit 1
}
mapfile -t files < <(find libsketch/src -name '*.cpp' | sort)
[ ${#files[@]} -gt 0 ] || { echo "check-tidy: no sources under libsketch/src" >&2; exit 1; }
jobs=${SKETCH_JOBS:-2}
log=$(mktemp)
trap 'rm -f "$log"' EXIT
status=0
printf '%s\n' "${files[@]}" | xargs -P "$jobs" -n 4 clang-tidy -p "$build" --quiet >"$log" 2>/dev/null ||
  status=$?
grep -E '(warning|error):' "$log" || true
echo "check-tidy: ${#files[@]} files, $(grep -cE '(warning|error):' "$log" || true) findings"
exit $((status != 0))
