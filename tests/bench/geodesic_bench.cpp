// SPDX-License-Identifier: GPL-3.0-or-later
// Geodesics on a scan: the edge graph (once a mesh), the edge path pulled straight (the
// preview), the exact path on its window and on the whole mesh (CGAL's own way: the ratio),
// and a heat-method distance field after its precomputation. The scan is $SKETCH_SCAN
// (scripts/fetch-dragon.sh gives the 871k-triangle dragon), else the bundled sample dragon.
//   build/tests/bench/sketch_geodesic_bench --benchmark_repetitions=3
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdlib>
#include <memory>
#include <string>

#include "geodesic/distance_field.h"
#include "geodesic/windowed_path.h"
#include "sketch/geodesics/path_shortening.h"
#include "sketch/mesh/ply_file.h"
#include "sketch/strokes/scene.h"

namespace sketch::geodesic {
namespace {

/// The scan, its scene, and two surface points a tenth of its diagonal apart (the points
/// nearest two fixed places 0.1 of the diagonal apart through the middle of the box).
struct Scan {
  std::string path;
  std::shared_ptr<const TriangleMesh> mesh;
  Scene scene;
  std::unique_ptr<EdgeGraph> graph;
  MeshPoint a, b;
  Scan() {
    const char* env = std::getenv("SKETCH_SCAN");
    path = env && *env ? env : SKETCH_SAMPLE_SCAN;
    mesh = std::make_shared<const TriangleMesh>(read_ply_file(path));
    scene.add_mesh(mesh);
    (void)scene.adjacency(0);
    graph = std::make_unique<EdgeGraph>(*mesh);
    const BBox box = mesh->bounds();
    const Vec3d lo(box.lower), hi(box.upper), mid = (lo + hi) * 0.5, d = hi - lo;
    const Vec3d step = normalize(Vec3d{d.x, 0, 0}) * (0.05 * length(d));
    a = mesh_point_of(scene.snap(mid - step)->hit);
    b = mesh_point_of(scene.snap(mid + step)->hit);
  }
  std::string label() const {
    return std::to_string(mesh->triangle_count()) + " triangles, " + path;
  }
};

Scan& scan() {
  static Scan s;
  return s;
}

void BM_EdgeGraphBuild(benchmark::State& state) {
  const TriangleMesh& mesh = *scan().mesh;
  for (auto _ : state) {
    EdgeGraph g(mesh);
    benchmark::DoNotOptimize(g.edges_of(0).size());
  }
  state.SetLabel(scan().label());
}
BENCHMARK(BM_EdgeGraphBuild)->Unit(benchmark::kMillisecond);

void BM_PreviewEdgePathPulledStraight(benchmark::State& state) {
  Scan& s = scan();
  double edge = 0, pulled = 0;
  for (auto _ : state) {
    const auto path = edge_graph_path(*s.graph, s.a, s.b);
    const MeshPath taut = shorten_path(*s.mesh, s.scene.adjacency(0), *path);
    edge = path->length;
    pulled = taut.length;
    benchmark::DoNotOptimize(taut.points.data());
  }
  state.counters["edge_length"] = edge;
  state.counters["pulled_length"] = pulled;
  state.SetLabel(scan().label());
}
BENCHMARK(BM_PreviewEdgePathPulledStraight)->Unit(benchmark::kMillisecond);

void BM_ExactPathOnItsWindow(benchmark::State& state) {
  Scan& s = scan();
  const MeshPoint stops[] = {s.a, s.b};
  std::vector<LegReport> legs;
  for (auto _ : state) {
    legs.clear();
    const GeodesicPath path =
        windowed_shortest_path(*s.graph, s.scene.adjacency(0), stops, {}, &legs);
    benchmark::DoNotOptimize(path.length);
  }
  state.counters["window_triangles"] = static_cast<double>(legs.at(0).window_triangles);
  state.counters["length"] = legs.at(0).length;
  state.SetLabel(scan().label());
}
BENCHMARK(BM_ExactPathOnItsWindow)->Unit(benchmark::kMillisecond);

/// Dragging the far point: the kept trees answer each move; the first move builds them.
void BM_DragEventWithKeptTrees(benchmark::State& state) {
  Scan& s = scan();
  MovingStop drag(*s.graph, s.scene.adjacency(0), {s.a, s.b}, 1);
  // Points near b, a few triangles apart: what one mouse move does.
  const Vec3d b = s.scene.reattach(world_hit(*s.mesh, s.b, s.scene.placement(0), 0))->point;
  const BBox box = s.mesh->bounds();
  const double step = 0.003 * length(Vec3d(box.upper) - Vec3d(box.lower));
  std::vector<MeshPoint> moves;
  for (int i = 0; i < 8; ++i)
    moves.push_back(mesh_point_of(
        s.scene.snap(b + Vec3d{step * std::cos(0.8 * i), step * std::sin(0.8 * i), 0})->hit));
  (void)drag.path_with(moves[0]);  // builds the trees
  std::size_t i = 0;
  for (auto _ : state) {
    const GeodesicPath path = drag.path_with(moves[i++ % moves.size()]);
    benchmark::DoNotOptimize(path.length);
  }
  state.counters["trees_built"] = drag.trees_built();
  state.SetLabel(scan().label());
}
BENCHMARK(BM_DragEventWithKeptTrees)->Unit(benchmark::kMillisecond);

/// The first move of a drag: the trees built on a window twice the path's length.
void BM_DragStartBuildsTheTrees(benchmark::State& state) {
  Scan& s = scan();
  for (auto _ : state) {
    MovingStop drag(*s.graph, s.scene.adjacency(0), {s.a, s.b}, 1);
    const GeodesicPath path = drag.path_with(s.b);
    benchmark::DoNotOptimize(path.path.points.data());
  }
  state.SetLabel(scan().label());
}
BENCHMARK(BM_DragStartBuildsTheTrees)->Unit(benchmark::kMillisecond)->Iterations(1);

/// CGAL's own way, the whole mesh (the conversion is outside the loop): the baseline.
void BM_ExactPathOnTheWholeMesh(benchmark::State& state) {
  Scan& s = scan();
  const GeodesicMesh whole(*s.mesh);
  for (auto _ : state) {
    const GeodesicPath path = shortest_path(whole, s.a, s.b);
    benchmark::DoNotOptimize(path.length);
    state.counters["length"] = path.length;
  }
  state.SetLabel(scan().label());
}
BENCHMARK(BM_ExactPathOnTheWholeMesh)->Unit(benchmark::kMillisecond)->Iterations(1);

void BM_DistanceFieldAfterPrecomputation(benchmark::State& state) {
  Scan& s = scan();
  static DistanceField field(*s.mesh);  // the precomputation, once (reported on stderr)
  const MeshPoint sources[] = {s.a};
  for (auto _ : state) {
    const std::vector<double> d = field.distances_from(sources);
    benchmark::DoNotOptimize(d.data());
  }
  state.SetLabel(scan().label());
}
BENCHMARK(BM_DistanceFieldAfterPrecomputation)->Unit(benchmark::kMillisecond)->Iterations(3);

void BM_DistanceFieldPrecomputation(benchmark::State& state) {
  Scan& s = scan();
  for (auto _ : state) {
    DistanceField field(*s.mesh);
    benchmark::DoNotOptimize(field.vertices_held());
  }
  state.SetLabel(scan().label());
}
BENCHMARK(BM_DistanceFieldPrecomputation)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace
}  // namespace sketch::geodesic

BENCHMARK_MAIN();
