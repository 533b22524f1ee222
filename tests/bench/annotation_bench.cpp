// SPDX-License-Identifier: GPL-3.0-or-later
// Micro-benchmarks of annotating a 1M-triangle scan: drawing a closed loop (projection,
// fitting, the bound surface path and its closing walk), its region's area alone, the region
// with its cut mesh, the mesh's adjacency, and measuring a document of 1,000 annotations.
#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>
#include <numbers>

#include "sketch/annotations/measurements.h"
#include "sketch/document/document.h"
#include "test_meshes.h"

namespace sketch {
namespace {

/// The 1M-triangle sphere of radius 1, its scene (BVH and adjacency built), and a camera 5
/// away looking at it.
struct Scan {
  std::shared_ptr<const TriangleMesh> mesh =
      std::make_shared<const TriangleMesh>(testing::uv_sphere(500, 1000));
  Scene scene;
  Camera camera;
  Scan() {
    scene.add_mesh(mesh);
    (void)scene.adjacency(0);
    camera.position = {0.3, 0.2, 5};
    camera.focal_point = {0, 0, 0};
    camera.view_up = {0, 1, 0};
    camera.view_angle = 30;
    camera.viewport_width = 800;
    camera.viewport_height = 600;
  }
};

Scan& scan() {
  static Scan s;
  return s;
}

/// A loop of n samples around (cx, cy), radius r pixels, its ends 0.5% of a turn apart.
Stroke loop(const Camera& camera, double cx, double cy, double r, int n = 200) {
  Stroke s;
  s.camera = camera;
  for (int i = 0; i < n; ++i) {
    const double a = 2 * std::numbers::pi * 0.995 * i / (n - 1);
    s.samples.push_back({cx + r * std::cos(a), cy + 0.8 * r * std::sin(a), 0.7, 0, 0, 0.005 * i});
  }
  return s;
}

void BM_AdjacencyBuild(benchmark::State& state) {
  const TriangleMesh& mesh = *scan().mesh;
  for (auto _ : state) {
    MeshAdjacency a(mesh);
    benchmark::DoNotOptimize(a.neighbour(0, 0));
  }
  state.SetLabel("sphere " + std::to_string(mesh.triangle_count()) + " triangles");
}
BENCHMARK(BM_AdjacencyBuild)->Unit(benchmark::kMillisecond);

void BM_DrawClosedLoop(benchmark::State& state) {
  Scan& s = scan();
  const Stroke stroke = loop(s.camera, 400, 300, 120);
  bool closed = false;
  for (auto _ : state) {
    DrawnStroke d = draw_stroke(s.scene, stroke);
    closed = d.closed;
    benchmark::DoNotOptimize(d.paths.data());
  }
  if (!closed) state.SkipWithError("the loop did not close");
}
BENCHMARK(BM_DrawClosedLoop)->Unit(benchmark::kMillisecond);

void BM_RegionArea(benchmark::State& state) {
  Scan& s = scan();
  const DrawnStroke d = draw_stroke(s.scene, loop(s.camera, 400, 300, 120));
  if (!d.closed) {
    state.SkipWithError("the loop did not close");
    return;
  }
  const auto detail = state.range(0) ? RegionDetail::cut_mesh : RegionDetail::area_only;
  double area = 0;
  for (auto _ : state) {
    const Region r = cut_region(s.scene, d.paths[0], {}, detail);
    // DoNotOptimize on the local itself leaves garbage in it with GCC 12 (Google Benchmark
    // 1.7, its issue 903): hand it the result, then copy.
    benchmark::DoNotOptimize(r.area);
    area = r.area;
  }
  state.SetLabel(std::string(state.range(0) ? "with cut mesh" : "area only") + ", path of " +
                 std::to_string(d.paths[0].points.size()) + " points, area " +
                 std::to_string(area));
}
BENCHMARK(BM_RegionArea)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

void BM_Measure1000(benchmark::State& state) {
  Scan& s = scan();
  Document doc;
  doc.meshes.push_back({"sphere.off", AffineTransform::identity(), "", nullptr});
  // 1,000 annotations: 100 closed loops (small, all over the front of the sphere), 900 lines.
  for (int k = 0; k < 100; ++k) {
    DrawnStroke d =
        draw_stroke(s.scene, loop(s.camera, 300 + 20 * (k % 10), 200 + 20 * (k / 10), 8, 60));
    doc.strokes.push_back(std::move(d));
  }
  for (int k = 0; k < 900; ++k) {
    Markup m;
    m.kind = MarkupKind::line;
    SurfaceHit a, b;
    a.point = {0, 0, 1};
    b.point = {0.001 * k, 0, 1};
    m.points = {{"", a}, {"", b}};
    doc.markups.push_back(m);
  }
  number_annotations(doc);
  // Arg 1: regions cached (as the app's table keeps them between refreshes), warmed first.
  RegionCache cache;
  RegionCache* use = state.range(0) ? &cache : nullptr;
  if (use) (void)measure_document(doc, &s.scene, use);
  std::size_t areas = 0;
  for (auto _ : state) {
    const auto rows = measure_document(doc, &s.scene, use);
    areas = 0;
    for (const Measurement& r : rows)
      areas += r.area.has_value();
    benchmark::DoNotOptimize(rows.data());
  }
  state.counters["areas"] = static_cast<double>(areas);
}
BENCHMARK(BM_Measure1000)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace sketch

BENCHMARK_MAIN();
