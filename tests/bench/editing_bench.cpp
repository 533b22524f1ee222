// SPDX-License-Identifier: GPL-3.0-or-later
// Dragging a knot of a curve drawn on a scan: each mouse event moves the knot to a new surface
// point and makes the piece's bound polyline again from the edited curve (sampling, snapping
// through the BVH, joining over the mesh). The scan is $SKETCH_SCAN (scripts/fetch-dragon.sh
// gives the 871k-triangle dragon), else the bundled sample dragon. Reports the median and p99
// of one event, besides Google Benchmark's mean.
//   build/tests/bench/sketch_editing_bench --benchmark_repetitions=3
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include "sketch/editing/knot_editing.h"
#include "sketch/mesh/ply_file.h"

namespace sketch {
namespace {

struct Drawn {
  std::string path;
  std::shared_ptr<const TriangleMesh> mesh;
  Scene scene;
  DrawnStroke stroke;
  Drawn() {
    const char* env = std::getenv("SKETCH_SCAN");
    path = env && *env ? env : SKETCH_SAMPLE_SCAN;
    mesh = std::make_shared<const TriangleMesh>(read_ply_file(path));
    scene.add_mesh(mesh);
    (void)scene.adjacency(0);
    const BBox box = mesh->bounds();
    const Vec3d lo(box.lower), hi(box.upper), mid = (lo + hi) * 0.5;
    Stroke s;
    s.camera.position = mid + Vec3d{0, 0, 2.2 * length(hi - lo)};
    s.camera.focal_point = mid;
    s.camera.viewport_width = 800;
    s.camera.viewport_height = 600;
    for (int i = 0; i < 200; ++i) {  // a wave across the middle of the view
      const double t = i / 199.0;
      s.samples.push_back({300 + 200 * t, 300 + 20 * std::sin(9 * t), 0.7, 0, 0, 0.005 * i});
    }
    stroke = draw_stroke(scene, s);
  }
};

Drawn& drawn() {
  static Drawn d;
  return d;
}

void BM_DragAKnot(benchmark::State& state) {
  Drawn& d = drawn();
  DrawnStroke stroke = d.stroke;
  const std::vector<Knot> all = knots(stroke);
  if (all.size() < 3 || stroke.paths.empty() || stroke.paths[0].points.empty()) {
    state.SkipWithError("the stroke did not land on the scan");
    return;
  }
  const std::size_t k = all.size() / 2;
  const double size = length(Vec3d(d.mesh->bounds().upper) - Vec3d(d.mesh->bounds().lower));
  // Targets along a short drag: surface points around the knot.
  std::vector<SurfaceHit> targets;
  for (int i = 0; i < 32; ++i) {
    const double a = 2 * 3.141592653589793 * i / 32;
    const Vec3d p = all[k].position + Vec3d{std::cos(a), std::sin(a), 0} * (0.01 * size);
    SnapOptions only;
    only.filter.only = {0};
    targets.push_back(d.scene.snap(p, only)->hit);
  }
  std::vector<double> ms;
  std::size_t i = 0, points = 0;
  for (auto _ : state) {
    const auto start = std::chrono::steady_clock::now();
    move_knot(stroke, d.scene, k, targets[i++ % targets.size()]);
    ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
                     .count());
    points = stroke.paths[all[k].piece].points.size();
  }
  std::sort(ms.begin(), ms.end());
  state.counters["median_ms"] = ms[ms.size() / 2];
  state.counters["p99_ms"] = ms[std::min(ms.size() - 1, ms.size() * 99 / 100)];
  state.counters["knots"] = static_cast<double>(all.size());
  state.counters["path_points"] = static_cast<double>(points);
  state.SetLabel(std::to_string(d.mesh->triangle_count()) + " triangles, " + d.path);
}
BENCHMARK(BM_DragAKnot)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace sketch

BENCHMARK_MAIN();
