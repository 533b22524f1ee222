// Micro-benchmarks: BVH build (serial and parallel) and closest-hit traversal (one by one, as
// an interleaved stream, with the stroke hint, any-hit) on CGAL's bunny00 and on a 1M-triangle
// sphere. The side-by-side
// comparison with other engines is `sketch3d-cli bench` (docs/performance.md).
#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>
#include <numbers>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "sketch/camera/camera.h"
#include "sketch/bvh/mesh_bvh.h"
#include "sketch/mesh/off_file.h"
#include "sketch/bvh/stroke_caster.h"
#include "test_meshes.h"

namespace sketch {
namespace {

const TriangleMesh& mesh_named(int which) {
  static const TriangleMesh bunny =
      read_off_file(std::string(SKETCH_CGAL_MESH_DIR) + "/bunny00.off");
  static const TriangleMesh sphere = testing::uv_sphere(500, 1000);  // ~1M triangles
  return which == 0 ? bunny : sphere;
}

const char* mesh_label(int which) {
  return which == 0 ? "bunny00" : "sphere1M";
}

/// A stroke: 1000 samples of a smooth screen curve, from one camera looking at the mesh.
std::vector<Ray> stroke_rays(const TriangleMesh& mesh, int strokes) {
  const BBox b = mesh.bounds();
  const Vec3d c(b.center());
  const double r = 0.5 * length(Vec3d(b.diagonal()));
  std::vector<Ray> rays;
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0, 1);
  for (int s = 0; s < strokes; ++s) {
    Camera cam;
    const double phi = 2 * std::numbers::pi * u(rng);
    cam.position = c + Vec3d{std::cos(phi), std::sin(phi), 0.3} * (3.5 * r);
    cam.focal_point = c;
    cam.view_up = {0, 0, 1};
    cam.viewport_width = cam.viewport_height = 1000;
    for (int i = 0; i < 1000; ++i) {
      const double t = i / 1000.0;
      rays.push_back(
          cam.ray(500 + 150 * std::sin(6.0 * t + s), 500 + 150 * std::cos(4.0 * t)).to_float());
    }
  }
  return rays;
}

void BM_BuildSah(benchmark::State& state) {
  const TriangleMesh& mesh = mesh_named(static_cast<int>(state.range(0)));
  MeshBvh::Options options;
  options.build_threads = static_cast<int>(state.range(1));
  for (auto _ : state) {
    MeshBvh bvh(mesh, options);
    benchmark::DoNotOptimize(bvh.wide().nodes.data());
  }
  state.SetLabel(std::string(mesh_label(static_cast<int>(state.range(0)))) + " threads " +
                 std::to_string(state.range(1)));
  state.counters["Mtris/s"] = benchmark::Counter(static_cast<double>(mesh.triangle_count()) * 1e-6,
                                                 benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_BuildSah)->ArgsProduct({{0, 1}, {1, 2}})->Unit(benchmark::kMillisecond);

struct Scene {
  std::unique_ptr<MeshBvh> bvh;
  std::vector<Ray> rays;
};

const Scene& scene(int which) {
  static Scene scenes[2];
  Scene& s = scenes[which];
  if (!s.bvh) {
    s.bvh = std::make_unique<MeshBvh>(mesh_named(which));
    s.rays = stroke_rays(mesh_named(which), 20);
  }
  return s;
}

void count_rays(benchmark::State& state, const Scene& s) {
  state.SetLabel(mesh_label(static_cast<int>(state.range(0))));
  state.counters["Mrays/s"] = benchmark::Counter(static_cast<double>(s.rays.size()) * 1e-6,
                                                 benchmark::Counter::kIsIterationInvariantRate);
}

void BM_ClosestHit(benchmark::State& state) {
  const Scene& s = scene(static_cast<int>(state.range(0)));
  for (auto _ : state)
    for (const Ray& r : s.rays)
      benchmark::DoNotOptimize(s.bvh->closest_hit(r));
  count_rays(state, s);
}
BENCHMARK(BM_ClosestHit)->Arg(0)->Arg(1);

void BM_StrokeStream(benchmark::State& state) {
  const Scene& s = scene(static_cast<int>(state.range(0)));
  std::vector<std::optional<MeshHit>> hits(s.rays.size());
  for (auto _ : state) {
    s.bvh->closest_hits(s.rays, hits);
    benchmark::DoNotOptimize(hits.data());
  }
  count_rays(state, s);
}
BENCHMARK(BM_StrokeStream)->Arg(0)->Arg(1);

void BM_StrokeHint(benchmark::State& state) {
  const Scene& s = scene(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    StrokeCaster caster(*s.bvh);
    for (const Ray& r : s.rays)
      benchmark::DoNotOptimize(caster.cast(r));
  }
  count_rays(state, s);
}
BENCHMARK(BM_StrokeHint)->Arg(0)->Arg(1);

void BM_StrokePackets(benchmark::State& state) {
  const Scene& s = scene(static_cast<int>(state.range(0)));
  std::vector<std::optional<MeshHit>> hits(s.rays.size());
  for (auto _ : state) {
    s.bvh->closest_hits_coherent(s.rays, hits);
    benchmark::DoNotOptimize(hits.data());
  }
  count_rays(state, s);
}
BENCHMARK(BM_StrokePackets)->Arg(0)->Arg(1);

void BM_AnyHit(benchmark::State& state) {
  const Scene& s = scene(static_cast<int>(state.range(0)));
  for (auto _ : state)
    for (const Ray& r : s.rays)
      benchmark::DoNotOptimize(s.bvh->any_hit(r));
  count_rays(state, s);
}
BENCHMARK(BM_AnyHit)->Arg(0)->Arg(1);

}  // namespace
}  // namespace sketch

BENCHMARK_MAIN();
