#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Makes the 10M-triangle benchmark mesh: the full-resolution dragon (scripts/fetch-dragon.sh)
# with every triangle split in 4 at its edge midpoints, then in 3 at its centroid:
# 871,414 x 12 = 10,456,968 triangles, written as binary PLY next to the dragon (not committed).
#   scripts/make-10m.sh BUILD_DIR [CACHE_DIR]   prints the path of the mesh
set -euo pipefail
build=${1:?usage: scripts/make-10m.sh BUILD_DIR [CACHE_DIR]}
dragon=$("$(dirname "$0")/fetch-dragon.sh" ${2:+"$2"})
out="$(dirname "$dragon")/dragon_10m.ply"
if [ ! -s "$out" ]; then
  "$build/app/sketch3d-cli" bench-mesh --mesh "$dragon" --out "$out.part" --subdivide 4,3 >&2
  mv "$out.part" "$out"
fi
echo "$out"
