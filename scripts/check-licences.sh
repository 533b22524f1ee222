#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Checks that every source file names its licence in an SPDX line near its top, and that the
# licence is the one LICENSE gives its folder: BSD-3-Clause for libsketch and its own tests,
# GPL-3.0-or-later for the rest. Prints each file that is wrong; exits 1 if there is one.
#   scripts/check-licences.sh [source-dir]
set -euo pipefail
cd "${1:-$(dirname "$0")/..}"

expected_licence() {
  case "$1" in
    libsketch/* | tests/unit/* | tests/fuzz/* | tests/install/*) echo "BSD-3-Clause" ;;
    *) echo "GPL-3.0-or-later" ;;
  esac
}

if git rev-parse --is-inside-work-tree >/dev/null 2>&1; then
  mapfile -t files < <(git ls-files --cached --others --exclude-standard)
else
  mapfile -t files < <(find . -path ./build\* -prune -o -type f -print | sed 's|^\./||')
fi

checked=0
bad=0
for f in "${files[@]}"; do
  [ -f "$f" ] || continue
  case "$f" in
    tests/fuzz/seeds/* | tests/fuzz/regressions/*) continue ;;
    *.cpp | *.h | *.cxx | *.hpp | *.py | *.sh | */CMakeLists.txt | CMakeLists.txt | *.cmake | *.cmake.in | *.xml | .ci/run) ;;
    *) continue ;;
  esac
  checked=$((checked + 1))
  want=$(expected_licence "$f")
  line=$(head -n 3 "$f" | grep -o 'SPDX-License-Identifier: [A-Za-z0-9.+-]*' || true)
  if [ -z "$line" ]; then
    echo "$f: no SPDX-License-Identifier line in its first 3 lines (expected $want)"
    bad=$((bad + 1))
  elif [ "${line#SPDX-License-Identifier: }" != "$want" ]; then
    echo "$f: says ${line#SPDX-License-Identifier: }, but LICENSE gives its folder $want"
    bad=$((bad + 1))
  fi
done
if [ "$checked" -eq 0 ]; then
  echo "check-licences: no source files found" >&2
  exit 1
fi
echo "check-licences: $checked source files, $bad wrong"
[ "$bad" -eq 0 ]
