// SPDX-License-Identifier: BSD-3-Clause
// The edge graph's shortest path (A*, checked against a plain Dijkstra over every vertex),
// its binding, and the ellipsoid windows and sub-meshes the exact solver works on.
#include "sketch/geodesics/edge_graph.h"

#include <gtest/gtest.h>

#include <cmath>
#include <queue>
#include <random>

#include "../test_meshes.h"
#include "sketch/bvh/closest_point.h"
#include "sketch/geodesics/geodesic_window.h"

namespace sketch {
namespace {

using testing::grid;
using testing::uv_sphere;

/// A point inside triangle k at barycentrics drawn from `rng`.
MeshPoint random_point(const TriangleMesh& m, std::mt19937& rng) {
  std::uniform_int_distribution<std::size_t> pick(0, m.triangle_count() - 1);
  std::uniform_real_distribution<double> u(0.05, 0.45);
  return {static_cast<std::int64_t>(pick(rng)), u(rng), u(rng)};
}

/// The same length by brute force: Dijkstra from `from`'s corners over the whole graph.
double dijkstra_length(const TriangleMesh& m, const EdgeGraph& g, const MeshPoint& from,
                       const MeshPoint& to) {
  const Vec3d p = local_position(m, from), q = local_position(m, to);
  std::vector<double> d(m.positions.size(), INFINITY);
  using E = std::pair<double, std::uint32_t>;
  std::priority_queue<E, std::vector<E>, std::greater<>> open;
  for (std::uint32_t c : m.triangles[static_cast<std::size_t>(from.triangle)]) {
    d[c] = length(Vec3d(m.positions[c]) - p);
    open.push({d[c], c});
  }
  while (!open.empty()) {
    const auto [dv, v] = open.top();
    open.pop();
    if (dv > d[v]) continue;
    for (const EdgeGraph::Edge& e : g.edges_of(v)) {
      const double nd = dv + length(Vec3d(m.positions[e.vertex]) - Vec3d(m.positions[v]));
      if (nd < d[e.vertex]) open.push({d[e.vertex] = nd, e.vertex});
    }
  }
  double best = from.triangle == to.triangle ? length(q - p) : INFINITY;
  for (std::uint32_t c : m.triangles[static_cast<std::size_t>(to.triangle)])
    best = std::min(best, d[c] + length(Vec3d(m.positions[c]) - q));
  return best;
}

/// Every point lies on its triangle, and the point before it on the same triangle.
void expect_bound(const TriangleMesh& m, const MeshPath& path) {
  ASSERT_GE(path.points.size(), 2u);
  double total = 0;
  for (std::size_t i = 1; i < path.points.size(); ++i) {
    const MeshPoint& h = path.points[i];
    EXPECT_GE(h.b1, 0);
    EXPECT_GE(h.b2, 0);
    EXPECT_LE(h.b1 + h.b2, 1);
    const Vec3d before = local_position(m, path.points[i - 1]);
    const auto& t = m.triangles[static_cast<std::size_t>(h.triangle)];
    const ClosestPoint c = closest_on_triangle(before, Vec3d(m.positions[t[0]]),
                                               Vec3d(m.positions[t[1]]), Vec3d(m.positions[t[2]]));
    EXPECT_LT(c.distance2, 1e-24) << "point " << i - 1 << " is off the triangle of point " << i;
    total += length(local_position(m, h) - before);
  }
  EXPECT_NEAR(total, path.length, 1e-12 * (1 + total));
}

TEST(EdgeGraph, PathBetweenGridVerticesFollowsTheEdges) {
  const TriangleMesh m = grid(10);
  const EdgeGraph g(m);
  // From vertex (0, 0) (corner 0 of triangle 0) to vertex (3, 1): one diagonal, two steps.
  const MeshPoint from{0, 0, 0};
  const MeshPoint to{2 * 2 + 1, 1, 0};  // square (2, 0), second triangle, corner 1 = (3, 1)
  ASSERT_LE(length(local_position(m, to) - Vec3d{0.3, 0.1, 0}), 1e-7);
  const auto path = edge_graph_path(g, from, to);
  ASSERT_TRUE(path);
  EXPECT_NEAR(path->length, (std::sqrt(2.0) + 2) / 10, 1e-7);
  expect_bound(m, *path);
  EXPECT_FALSE(edge_graph_path(g, from, to, 0.3));  // shorter than any path: none
}

TEST(EdgeGraph, AStarFindsWhatDijkstraFinds) {
  for (const TriangleMesh& m : {grid(12), uv_sphere(24, 48)}) {
    const EdgeGraph g(m);
    std::mt19937 rng(11);
    for (int i = 0; i < 40; ++i) {
      const MeshPoint a = random_point(m, rng), b = random_point(m, rng);
      const auto path = edge_graph_path(g, a, b);
      ASSERT_TRUE(path);
      EXPECT_NEAR(path->length, dijkstra_length(m, g, a, b), 1e-12) << "pair " << i;
      EXPECT_GE(path->length, length(local_position(m, b) - local_position(m, a)) - 1e-12);
      expect_bound(m, *path);
      EXPECT_EQ(path->points.front(), a);
      EXPECT_EQ(path->points.back(), b);
    }
  }
}

TEST(EdgeGraph, OneTriangleOtherPartsAndDegenerateFaces) {
  TriangleMesh m = grid(2);
  const auto n = static_cast<std::uint32_t>(m.positions.size());
  m.positions.push_back({5, 5, 0});
  m.positions.push_back({6, 5, 0});
  m.positions.push_back({5, 6, 0});
  m.triangles.push_back({n, n + 1, n + 2});  // another part
  m.triangles.push_back({0, 0, 1});          // degenerate: no edges
  const EdgeGraph g(m);
  const MeshPoint a{0, 0.2, 0.1}, b{0, 0.5, 0.3};
  const auto same = edge_graph_path(g, a, b);
  ASSERT_TRUE(same);
  EXPECT_EQ(same->points.size(), 2u);
  EXPECT_NEAR(same->length, length(local_position(m, b) - local_position(m, a)), 1e-15);
  const MeshPoint far{static_cast<std::int64_t>(m.triangle_count() - 2), 0.3, 0.3};
  EXPECT_FALSE(edge_graph_path(g, a, far));
  EXPECT_EQ(g.edges_of(n).size(), 2u);  // a lone triangle's corner: its two edges
}

TEST(GeodesicWindow, HoldsEveryTriangleAPathNoLongerThanLCanTouch) {
  const TriangleMesh m = uv_sphere(24, 48);
  std::mt19937 rng(3);
  for (int i = 0; i < 6; ++i) {
    const MeshPoint pa = random_point(m, rng), pb = random_point(m, rng);
    const Vec3d a = local_position(m, pa), b = local_position(m, pb);
    const double L = length(b - a) * 1.3 + 0.05;
    const std::vector<std::uint32_t> window = ellipsoid_window(m, a, b, L);
    std::vector<bool> in(m.triangle_count(), false);
    for (std::uint32_t k : window)
      in[k] = true;
    EXPECT_LT(window.size(), m.triangle_count());
    // Complete: a triangle with any sampled point inside the ellipsoid is in the window.
    for (std::size_t k = 0; k < m.triangle_count(); ++k) {
      const auto& t = m.triangles[k];
      const Vec3d p0(m.positions[t[0]]), p1(m.positions[t[1]]), p2(m.positions[t[2]]);
      for (double u = 0; u <= 1; u += 0.125)
        for (double v = 0; u + v <= 1; v += 0.125) {
          const Vec3d x = p0 * (1 - u - v) + p1 * u + p2 * v;
          if (length(x - a) + length(x - b) <= L) EXPECT_TRUE(in[k]) << "triangle " << k;
        }
    }
    // And every edge-graph path within L runs through window triangles only.
    const EdgeGraph g(m);
    if (const auto path = edge_graph_path(g, pa, pb, L))
      for (const MeshPoint& p : path->points)
        EXPECT_TRUE(in[static_cast<std::size_t>(p.triangle)]);
  }
}

TEST(GeodesicWindow, SubMeshKeepsPointsAndNumbersBothWays) {
  TriangleMesh m = uv_sphere(12, 24);
  m.origin = {1000, 2000, 3000};
  const std::vector<std::uint32_t> some{5, 17, 18, 40};
  const SubMesh sub = sub_mesh(m, some);
  EXPECT_EQ(sub.mesh.origin, m.origin);
  ASSERT_EQ(sub.mesh.triangle_count(), some.size());
  for (std::size_t i = 0; i < some.size(); ++i) {
    EXPECT_EQ(sub.triangle_of[i], some[i]);
    EXPECT_EQ(sub.local_triangle(some[i]), static_cast<std::int64_t>(i));
    const MeshPoint whole{some[i], 0.2, 0.3};
    const MeshPoint local{static_cast<std::int64_t>(i), 0.2, 0.3};
    EXPECT_EQ(local_position(sub.mesh, local), local_position(m, whole));
  }
  EXPECT_EQ(sub.local_triangle(6), -1);
  EXPECT_EQ(sub.local_triangle(-1), -1);
  EXPECT_EQ(sub.local_triangle(static_cast<std::int64_t>(m.triangle_count())), -1);
  EXPECT_LE(sub.mesh.positions.size(), 12u);  // only the vertices those four use
}

}  // namespace
}  // namespace sketch
