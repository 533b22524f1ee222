#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Runs the sketch3d ParaView plugin tests: pvbatch scripts, serial, under Xvfb where a render
# view is involved, and on 2 MPI ranks. Usage: run.sh OUTDIR
# Needs SKETCH_PLUGIN (SketchPlugin.so), SKETCH_CLI (sketch3d-cli, the reference) and
# PYTHONPATH naming ParaView's Python (scripts/paraview-test.sh sets all three).
# Prints "N passed, N failed" last; exits non-zero when a test failed.
set -u
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "${here}/../.." && pwd)"
out="${1:-${root}/build-paraview/tests}"
mkdir -p "${out}"
: "${SKETCH_PLUGIN:?set SKETCH_PLUGIN to SketchPlugin.so}" "${SKETCH_CLI:?set SKETCH_CLI}"
export SKETCH_PLUGIN
mesh="${root}/resources/sample/dragon.ply"
camera="${root}/tests/data/strokes/dragon_camera.json"
stroke="${root}/tests/data/strokes/dragon_stroke.csv"
passed=0
failed=0

run() {
  local name=$1
  shift
  local start=$SECONDS
  if timeout 600 "$@" >"${out}/${name}.log" 2>&1; then
    passed=$((passed + 1))
    echo "PASS ${name} ($((SECONDS - start)) s)"
  else
    failed=$((failed + 1))
    echo "FAIL ${name} ($((SECONDS - start)) s): ${out}/${name}.log"
    grep -E '^(FAIL|Traceback|  File|[A-Za-z]*Error)' "${out}/${name}.log" | head -20
  fi
}

# The reference: sketch3d-cli on the same mesh file, camera and stroke.
run cli_reference bash -c "
  set -e
  '${SKETCH_CLI}' project --mesh '${mesh}' --camera '${camera}' --stroke '${stroke}' --out '${out}/ref.csv'
  '${SKETCH_CLI}' project --mesh '${mesh}' --camera '${camera}' --stroke '${stroke}' --out '${out}/ref.vtp'
  '${SKETCH_CLI}' project --mesh '${mesh}' --plane '0 0 0 0 0 1' --label ridge \
    --camera '${camera}' --stroke '${stroke}' --out '${out}/doc.sketch.json'
  '${SKETCH_CLI}' export '${out}/doc.sketch.json' --format vtp --out '${out}/doc.vtp'"

run defaults pvbatch "${here}/test_defaults.py" "${out}"
run reader pvbatch "${here}/test_reader.py" "${out}"
run projection pvbatch "${here}/test_projection.py" "${out}"
# A display number away from xvfb-run's default 99, which other test suites on the machine use.
xvfb=(xvfb-run -a -n $((200 + RANDOM % 600)) -s "-screen 0 1280x1024x24")
run camera_from_view "${xvfb[@]}" pvbatch "${here}/test_camera_view.py" "${out}"
run curve_on_surface pvbatch "${here}/test_curve_on_surface.py" "${out}"
run georeferenced pvbatch "${here}/test_georeferenced.py" "${out}"
run surface_cache pvbatch "${here}/test_surface_cache.py" "${out}"
mpi=(mpiexec -n 2 --oversubscribe -x PYTHONPATH -x SKETCH_PLUGIN)
[ "$(id -u)" -ne 0 ] || mpi+=(--allow-run-as-root)
run mpi_2_ranks "${mpi[@]}" pvbatch "${here}/test_mpi.py" "${out}"

echo "${passed} passed, ${failed} failed"
[ "${failed}" -eq 0 ]
