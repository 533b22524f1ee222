#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Prints the README's results tables from `sketch3d-cli bench --json`:
# - for each mesh and each of the stroke, mixed and random ray kinds, one Markdown row with
#   Mrays/s and the ratio to Embree per engine, and the fastest sketch mode's ratio to CGAL and
#   to vtkStaticCellLocator;
# - for each mesh, the build times with one and two threads and the bytes per triangle.
#
#   scripts/bench-table.sh CLI COUNT RUNS MESH...
#
# CLI is the sketch3d-cli binary, COUNT the rays per run, RUNS how many separate bench processes
# to run per row. Every figure is the median over the RUNS processes of each run's own median
# over 5 repetitions (the engines alternate within a run), and every ratio is the median of the
# per-run ratios. Expect a minute or two per mesh and run.
set -euo pipefail
cli=$1 count=$2 runs=$3
shift 3
engines=sketch,sketch-plain,sketch-stream,embree,embree-robust,cgal,vtk-static
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
m=0
for mesh in "$@"; do
  for run in $(seq "$runs"); do
    for kind in stroke mixed random; do
      "$cli" bench --mesh "$mesh" --kind "$kind" --count "$count" --reps 5 --engines "$engines" \
        --json 2>/dev/null >"$out/$m-rays-$kind-$run.json"
    done
    for threads in 1 2; do
      "$cli" bench --mesh "$mesh" --kind stroke --count 1000 --reps 5 --build-threads "$threads" \
        --engines sketch,embree --json 2>/dev/null >"$out/$m-build-$threads-$run.json"
    done
  done
  m=$((m + 1))
done
python3 - "$out" "$m" <<'PY'
import json, os, statistics, sys
d, meshes = sys.argv[1], int(sys.argv[2])
def load(prefix):
    return [json.load(open(os.path.join(d, f))) for f in sorted(os.listdir(d))
            if f.startswith(prefix)]
def med(runs, name, field):
    return statistics.median(next(e for e in r['engines'] if e['name'] == name)[field]
                             for r in runs)
def label(r):
    return f"{os.path.basename(r['mesh'])} ({r['triangles']:,})"
rows, builds, names = [], [], []
for m in range(meshes):
    for kind in ('stroke', 'mixed', 'random'):
        runs = load(f"{m}-rays-{kind}-")
        names = [e['name'] for e in runs[0]['engines']]
        cells = [f"{med(runs, n, 'mrays_per_s'):.2f} ({med(runs, n, 'ratio_to_embree'):.2f}×)"
                 for n in names]
        def best_over(other):
            return statistics.median(
                max(e['mrays_per_s'] for e in r['engines'] if e['name'].startswith('sketch')) /
                next(e for e in r['engines'] if e['name'] == other)['mrays_per_s'] for r in runs)
        cells.append(f"{best_over('cgal'):.1f}× / {best_over('vtk-static'):.0f}×")
        rows.append(f"| {label(runs[0])} | {kind} | " + " | ".join(cells) + " |")
    one, two = load(f"{m}-build-1-"), load(f"{m}-build-2-")
    def build(runs):
        return (f"{med(runs, 'sketch', 'build_ms'):.0f} / {med(runs, 'embree', 'build_ms'):.0f} ms "
                f"({med(runs, 'sketch', 'build_ratio_to_embree'):.2f}×)")
    r = two[0]
    per_tri = lambda n: (med(two, n, 'bytes') + r['mesh_bytes']) / r['triangles']
    builds.append(f"| {label(r)} | {build(one)} | {build(two)} | {per_tri('sketch'):.1f} | "
                  f"{per_tri('embree'):.1f} |")
print("Mrays/s (ratio to embree); last column: the fastest sketch mode against cgal / vtk-static.")
print()
print("| mesh (triangles) | rays | " + " | ".join(names) + " | best sketch ÷ cgal / vtk-static |")
print("|---|---|" + "---|" * (len(names) + 1))
print("\n".join(rows))
print()
print("| mesh (triangles) | build, 1 thread: sketch / Embree | build, 2 threads: sketch / Embree | "
      "sketch B/tri with the mesh | Embree B/tri with the mesh |")
print("|---|---|---|---|---|")
print("\n".join(builds))
PY
