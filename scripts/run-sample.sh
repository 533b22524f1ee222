#!/usr/bin/env bash
# Runs sketch3d on the bundled sample scan. Until the desktop app lands, this shows what the
# headless core finds on it: the mesh, its BVH, and a stroke of camera rays cast onto it.
set -euo pipefail
build=${1:-build}
top="$(cd "$(dirname "$0")/.." && pwd)"
mesh="$top/resources/sample/dragon.ply"
cli="$build/app/sketch3d-cli"
if [ -x "$build/app/sketch3d" ]; then
  exec "$build/app/sketch3d"
fi
"$cli" info --mesh "$mesh"
# A stroke of 1000 rays from one eye across the dragon's middle.
rays=$(mktemp)
trap 'rm -f "$rays"' EXIT
awk 'BEGIN { for (i = 0; i < 1000; i++) { x = -0.1 + 0.19 * i / 999;
  printf "0 0.125 0.6 %.6f %.6f -0.6\n", x, 0.03 * sin(i / 80.0) }}' \
  >"$rays"
"$cli" raycast --mesh "$mesh" --rays "$rays" | awk '{ hits += $1 } END {
  printf "stroke of %d samples: %d hit the dragon\n", NR, hits }'
