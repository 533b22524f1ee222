#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Checks that libsketch's public headers and its sources mirror each other folder for folder:
# every concept folder under include/sketch/ has a folder of the same name under src/ and the
# other way round, and every source file X.cpp in src/<concept>/ whose header is public sits
# beside it at include/sketch/<concept>/X.h (no public header of a concept lives elsewhere).
#   scripts/check-layout.sh [source-dir]
set -euo pipefail
cd "${1:-$(dirname "$0")/..}/libsketch"
bad=0
for d in include/sketch/*/; do
  c=$(basename "$d")
  [ -d "src/$c" ] || { echo "include/sketch/$c/ has no src/$c/"; bad=$((bad + 1)); }
done
for d in src/*/; do
  c=$(basename "$d")
  [ -d "include/sketch/$c" ] || { echo "src/$c/ has no include/sketch/$c/"; bad=$((bad + 1)); }
done
# A header name that appears in two concepts' folders would mean the concept is split.
dups=$(find include/sketch -mindepth 2 -name '*.h' -printf '%f\n' | sort | uniq -d)
for h in $dups; do
  echo "header $h is in more than one concept folder"
  bad=$((bad + 1))
done
# A source whose header is public must implement it in the same concept.
while IFS= read -r src; do
  c=$(basename "$(dirname "$src")")
  name=$(basename "$src" .cpp)
  found=$(find include/sketch -mindepth 2 -name "$name.h" | head -n 1)
  if [ -n "$found" ] && [ "$found" != "include/sketch/$c/$name.h" ]; then
    echo "$src implements $found: move one of them so the folders match"
    bad=$((bad + 1))
  fi
done < <(find src -mindepth 2 -name '*.cpp' | sort)
echo "check-layout: $bad problems"
[ "$bad" -eq 0 ]
