#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Opens the bundled sample scan (resources/sample/, the Stanford dragon) in sketch3d, with a
# drawing plane: what `./setup.sh run` ends with.
#   scripts/run-sample.sh [BUILD_DIR] [sketch3d options...]
# BUILD_DIR defaults to build/; further arguments go to sketch3d (for instance
# `--screenshot out.png --quit`).
set -euo pipefail
build=${1:-build}
shift || true
top="$(cd "$(dirname "$0")/.." && pwd)"
app="$build/app/sketch3d"
if [ ! -x "$app" ]; then
  echo "run-sample: $app is not built; run ./setup.sh run, or build the sketch3d target" \
    "(cmake --build $build --target sketch3d)" >&2
  exit 1
fi
if [ -z "${DISPLAY:-}" ] && [ -z "${WAYLAND_DISPLAY:-}" ] && [ -z "${QT_QPA_PLATFORM:-}" ]; then
  echo "run-sample: no display (DISPLAY and WAYLAND_DISPLAY are unset); run it in a desktop" \
    "session, or under xvfb-run -a with --screenshot OUT.png --quit" >&2
  exit 1
fi
# With no document or mesh, sketch3d opens the sample scan it finds here.
SKETCH3D_RESOURCES="$top/resources" exec "$app" "$@"
