// SPDX-License-Identifier: GPL-3.0-or-later
// Micro-benchmarks: BVH build (serial and parallel) and closest-hit traversal (one by one, as
// an interleaved stream, with the stroke hint, any-hit) of 20 strokes of `sketch3d-cli bench`
// (tools/ray_sets) on CGAL's bunny00 and on a 1M-triangle sphere. The side-by-side
// comparison with other engines is `sketch3d-cli bench` (docs/performance.md).
#include <benchmark/benchmark.h>

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "ray_sets/ray_set.h"
#include "sketch/bvh/mesh_bvh.h"
#include "sketch/bvh/stroke_caster.h"
#include "sketch/mesh/off_file.h"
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
    s.rays = rays::stroke_rays(*s.bvh, 20 * rays::kStrokeSamples).rays;  // the bench's strokes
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
