// SPDX-License-Identifier: BSD-3-Clause
// shorten_path: edge-graph paths and edge-crossing polylines pulled straight on flat grids,
// cubes and spheres; paths kept on their side of a bump, walls at borders, degenerate inputs.
#include "sketch/geodesics/path_shortening.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <numbers>
#include <optional>
#include <random>
#include <string>
#include <tuple>
#include <vector>

#include "../test_meshes.h"
#include "sketch/geodesics/edge_graph.h"

namespace sketch {
namespace {

/// A flat n x n grid over [0,1]^2 with its interior vertices jittered in the plane and each
/// square's diagonal chosen at random: no straight line runs along the edges.
TriangleMesh irregular_grid(int n, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> jitter(-0.3, 0.3);
  TriangleMesh m;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      const bool inside = i > 0 && i < n && j > 0 && j < n;
      const double x = (i + (inside ? jitter(rng) : 0)) / n,
                   y = (j + (inside ? jitter(rng) : 0)) / n;
      m.positions.push_back({static_cast<float>(x), static_cast<float>(y), 0.0f});
    }
  const auto id = [&](int i, int j) { return static_cast<std::uint32_t>(j * (n + 1) + i); };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      if (rng() % 2) {
        m.triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
        m.triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
      } else {
        m.triangles.push_back({id(i, j), id(i + 1, j), id(i, j + 1)});
        m.triangles.push_back({id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)});
      }
    }
  return m;
}

/// The point of the mesh above (x, y) (meshes that are height fields over the xy plane).
MeshPoint locate(const TriangleMesh& m, double x, double y) {
  for (std::size_t k = 0; k < m.triangle_count(); ++k) {
    const auto& t = m.triangles[k];
    const Vec3d a(m.positions[t[0]]), b(m.positions[t[1]]), c(m.positions[t[2]]);
    const double d = (b.x - a.x) * (c.y - a.y) - (c.x - a.x) * (b.y - a.y);
    const double b1 = ((x - a.x) * (c.y - a.y) - (c.x - a.x) * (y - a.y)) / d;
    const double b2 = ((b.x - a.x) * (y - a.y) - (x - a.x) * (b.y - a.y)) / d;
    if (b1 >= 0 && b2 >= 0 && b1 + b2 <= 1) return {static_cast<std::int64_t>(k), b1, b2};
  }
  ADD_FAILURE() << "no triangle above " << x << ", " << y;
  return {};
}

double distance_to_segment(const Vec3d& p, const Vec3d& a, const Vec3d& b) {
  const double t = std::clamp(dot(p - a, b - a) / dot(b - a, b - a), 0.0, 1.0);
  return length(p - (a + (b - a) * t));
}

/// The bound-path contract: ends kept, barycentrics in range, and each point's triangle holds
/// the one before (every corner the previous point has weight on is one of its vertices).
void expect_bound_path(const TriangleMesh& m, const MeshPath& in, const MeshPath& out) {
  ASSERT_GE(out.points.size(), 2u);
  EXPECT_EQ(out.points.front(), in.points.front());
  EXPECT_EQ(out.points.back(), in.points.back());
  for (std::size_t i = 0; i < out.points.size(); ++i) {
    const MeshPoint& p = out.points[i];
    SCOPED_TRACE("point " + std::to_string(i));
    ASSERT_GE(p.triangle, 0);
    ASSERT_LT(static_cast<std::size_t>(p.triangle), m.triangle_count());
    for (double w : {p.b1, p.b2, 1 - p.b1 - p.b2}) {
      EXPECT_TRUE(std::isfinite(w));
      EXPECT_GE(w, -1e-12);
      EXPECT_LE(w, 1 + 1e-12);
    }
    if (i == 0) continue;
    const MeshPoint& q = out.points[i - 1];
    const auto& qt = m.triangles[static_cast<std::size_t>(q.triangle)];
    const auto& pt = m.triangles[static_cast<std::size_t>(p.triangle)];
    const double qw[3] = {1 - q.b1 - q.b2, q.b1, q.b2};
    for (int c = 0; c < 3; ++c)
      if (qw[c] > 1e-12) EXPECT_NE(std::find(pt.begin(), pt.end(), qt[c]), pt.end());
  }
  EXPECT_NEAR(out.length, polyline_length(m, out), 1e-12 * (1 + out.length));
}

MeshPath edge_path(const TriangleMesh& m, const MeshPoint& a, const MeshPoint& b) {
  const EdgeGraph graph(m);
  auto path = edge_graph_path(graph, a, b);
  EXPECT_TRUE(path.has_value());
  return path.value_or(MeshPath{});
}

/// A polyline of edge crossings: straight in the xy plane from each waypoint to the next (a
/// drawn stroke's bound points on a height field). Waypoints must avoid edges and vertices.
MeshPath crossing_path(const TriangleMesh& m, const MeshAdjacency& adj,
                       const std::vector<std::pair<double, double>>& waypoints) {
  MeshPath path;
  path.points.push_back(locate(m, waypoints[0].first, waypoints[0].second));
  for (std::size_t w = 1; w < waypoints.size(); ++w) {
    const MeshPoint goal = locate(m, waypoints[w].first, waypoints[w].second);
    const double px = waypoints[w - 1].first, py = waypoints[w - 1].second;
    const double qx = waypoints[w].first, qy = waypoints[w].second;
    auto t = static_cast<std::uint32_t>(path.points.back().triangle);
    double s_now = 0;
    for (int guard = 0; t != goal.triangle && guard < 100000; ++guard) {
      const auto& c = m.triangles[t];
      int exit = -1;
      double exit_s = 2, exit_u = 0;
      for (int e = 0; e < 3; ++e) {
        const Vec3d a(m.positions[c[e]]), b(m.positions[c[(e + 1) % 3]]);
        const double dx = qx - px, dy = qy - py, ex = b.x - a.x, ey = b.y - a.y;
        const double den = dx * ey - dy * ex;
        if (den == 0) continue;
        const double s = ((a.x - px) * ey - (a.y - py) * ex) / den;
        const double u = ((a.x - px) * dy - (a.y - py) * dx) / den;
        if (s > s_now + 1e-12 && s < exit_s && u >= 0 && u <= 1) {
          exit = e;
          exit_s = s;
          exit_u = u;
        }
      }
      if (exit < 0) break;
      double wts[3] = {0, 0, 0};
      wts[exit] = 1 - exit_u;
      wts[(exit + 1) % 3] = exit_u;
      path.points.push_back({t, wts[1], wts[2]});
      s_now = exit_s;
      t = adj.neighbour(t, exit);
      if (t == MeshAdjacency::kNoTriangle) break;
    }
    EXPECT_EQ(static_cast<std::int64_t>(t), goal.triangle) << "walk to waypoint " << w;
    path.points.push_back(goal);
  }
  path.length = polyline_length(m, path);
  return path;
}

TEST(PathShortening, FlatGridEdgePathBecomesTheStraightSegment) {
  const TriangleMesh m = irregular_grid(20, 7);
  const MeshAdjacency adj(m);
  for (const auto& [ax, ay, bx, by] : std::vector<std::tuple<double, double, double, double>>{
           {0.13, 0.21, 0.87, 0.64}, {0.91, 0.08, 0.11, 0.93}, {0.52, 0.47, 0.55, 0.71}}) {
    const MeshPoint a = locate(m, ax, ay), b = locate(m, bx, by);
    const MeshPath in = edge_path(m, a, b);
    const MeshPath out = shorten_path(m, adj, in);
    const Vec3d pa = local_position(m, a), pb = local_position(m, b);
    const double straight = length(pb - pa);
    EXPECT_GT(in.length, straight * (1 + 1e-3)) << "the edge path is not straight already";
    EXPECT_NEAR(out.length, straight, 1e-12 * straight);
    expect_bound_path(m, in, out);
    for (const MeshPoint& p : out.points)
      EXPECT_LT(distance_to_segment(local_position(m, p), pa, pb), 1e-12);
  }
}

TEST(PathShortening, FlatGridCrossingPolylineBecomesTheStraightSegment) {
  const TriangleMesh m = irregular_grid(20, 11);
  const MeshAdjacency adj(m);
  const MeshPath in = crossing_path(m, adj, {{0.12, 0.15}, {0.43, 0.71}, {0.88, 0.33}});
  const MeshPath out = shorten_path(m, adj, in);
  const double straight =
      length(local_position(m, in.points.back()) - local_position(m, in.points.front()));
  EXPECT_NEAR(out.length, straight, 1e-12 * straight);
  expect_bound_path(m, in, out);
}

/// The surface of [0,1]^3, each face split into n x n squares of two triangles, vertices
/// shared along the cube's edges.
TriangleMesh subdivided_cube(int n) {
  TriangleMesh m;
  std::map<std::tuple<int, int, int>, std::uint32_t> ids;
  const auto id = [&](int x, int y, int z) {
    auto [it, fresh] = ids.try_emplace({x, y, z}, static_cast<std::uint32_t>(m.positions.size()));
    if (fresh)
      m.positions.push_back(
          {static_cast<float>(x) / n, static_cast<float>(y) / n, static_cast<float>(z) / n});
    return it->second;
  };
  for (int axis = 0; axis < 3; ++axis)
    for (int level : {0, n})
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
          const auto at = [&](int u, int v) {
            int c[3];
            c[axis] = level;
            c[(axis + 1) % 3] = u;
            c[(axis + 2) % 3] = v;
            return id(c[0], c[1], c[2]);
          };
          m.triangles.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1)});
          m.triangles.push_back({at(i, j), at(i + 1, j + 1), at(i, j + 1)});
        }
  return m;
}

TEST(PathShortening, CubeAcrossAnEdgeIsTheUnfoldedSegment) {
  const TriangleMesh m = subdivided_cube(5);
  const MeshAdjacency adj(m);
  // On the top face z = 1 and on the face x = 1; unfolded about their shared edge the second
  // point lies at (1 + (1 - z), y) in the top face's plane.
  const auto on_face = [&](Vec3d p) {
    for (std::size_t k = 0; k < m.triangle_count(); ++k) {
      const auto& t = m.triangles[k];
      const Vec3d a(m.positions[t[0]]), e1 = Vec3d(m.positions[t[1]]) - a,
                                        e2 = Vec3d(m.positions[t[2]]) - a, d = p - a,
                                        nrm = cross(e1, e2);
      if (std::abs(dot(d, nrm)) > 1e-12 * length(nrm)) continue;
      const double b1 = dot(cross(d, e2), nrm) / dot(nrm, nrm);
      const double b2 = dot(cross(e1, d), nrm) / dot(nrm, nrm);
      if (b1 >= 0 && b2 >= 0 && b1 + b2 <= 1)
        return MeshPoint{static_cast<std::int64_t>(k), b1, b2};
    }
    ADD_FAILURE();
    return MeshPoint{};
  };
  const MeshPoint a = on_face({0.31, 0.62, 1}), b = on_face({1, 0.43, 0.27});
  const MeshPath in = edge_path(m, a, b);
  const MeshPath out = shorten_path(m, adj, in);
  const double unfolded = std::hypot(1 + (1 - 0.27) - 0.31, 0.62 - 0.43);
  EXPECT_NEAR(out.length, unfolded, 1e-9 * unfolded);
  expect_bound_path(m, in, out);
}

/// The point of the sphere mesh on the ray from the centre along `d`.
MeshPoint on_sphere(const TriangleMesh& m, const Vec3d& d) {
  for (std::size_t k = 0; k < m.triangle_count(); ++k) {
    const auto& t = m.triangles[k];
    const Vec3d a(m.positions[t[0]]), e1 = Vec3d(m.positions[t[1]]) - a,
                                      e2 = Vec3d(m.positions[t[2]]) - a;
    const Vec3d p = cross(d, e2);
    const double det = dot(e1, p);
    if (std::abs(det) < 1e-15) continue;
    const Vec3d s = -a;
    const double b1 = dot(s, p) / det, b2 = dot(d, cross(s, e1)) / det;
    const double hit = dot(e2, cross(s, e1)) / det;
    if (hit > 0 && b1 >= 0 && b2 >= 0 && b1 + b2 <= 1)
      return {static_cast<std::int64_t>(k), b1, b2};
  }
  ADD_FAILURE();
  return {};
}

TEST(PathShortening, SphereQuarterWayRoundIsNearTheGreatCircle) {
  const TriangleMesh m = testing::uv_sphere(48, 96);
  const MeshAdjacency adj(m);
  const auto dir = [](double theta, double phi) {
    return Vec3d{std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta)};
  };
  // Pairs of directions a right angle apart: off the rings and meridians of the mesh.
  for (const auto& [t1, p1, t2, p2] : std::vector<std::tuple<double, double, double, double>>{
           {1.21, 0.33, 0.0, 0.0}, {0.71, 0.1, 0.3, 2.0}}) {
    const Vec3d da = dir(t1, p1), db = normalize(cross(da, dir(t2 + 0.9, p2)));
    const MeshPoint a = on_sphere(m, da), b = on_sphere(m, db);
    const MeshPath in = edge_path(m, a, b);
    const MeshPath out = shorten_path(m, adj, in);
    const double arc = std::acos(dot(da, db));
    const double chord = length(local_position(m, b) - local_position(m, a));
    EXPECT_NEAR(arc, std::numbers::pi / 2, 0.05);
    EXPECT_LT(std::abs(out.length - arc), 0.005 * arc) << "edge path " << in.length;
    EXPECT_GE(out.length, chord);
    EXPECT_LE(out.length, in.length);
    expect_bound_path(m, in, out);
  }
}

/// A flat grid with a tall cone of base radius 0.2 standing at (0.5, 0.5).
TriangleMesh grid_with_cone(int n) {
  TriangleMesh m = testing::grid(n);
  for (Vec3f& p : m.positions) {
    const double r = std::hypot(p.x - 0.5, p.y - 0.5);
    p.z = static_cast<float>(2.0 * std::max(0.0, 1 - r / 0.2));
  }
  return m;
}

TEST(PathShortening, PathRoundABumpStaysOnItsSide) {
  const TriangleMesh m = grid_with_cone(60);
  const MeshAdjacency adj(m);
  const MeshPoint a = locate(m, 0.103, 0.501), b = locate(m, 0.897, 0.502);
  const MeshPoint via = locate(m, 0.501, 0.853);
  MeshPath edges = edge_path(m, a, via);
  const MeshPath second = edge_path(m, via, b);
  edges.points.insert(edges.points.end(), second.points.begin() + 1, second.points.end());
  edges.length += second.length;
  const MeshPath drawn =
      crossing_path(m, adj, {{0.103, 0.501}, {0.3, 0.8}, {0.7, 0.81}, {0.897, 0.502}});
  // Round the cone's base circle from the left: two tangents and the arc between them.
  const double round = 2 * std::sqrt(0.4 * 0.4 - 0.2 * 0.2) + 0.2 * std::numbers::pi / 3;
  for (const MeshPath* in : std::vector<const MeshPath*>{&edges, &drawn}) {
    const MeshPath out = shorten_path(m, adj, *in, 64);
    expect_bound_path(m, *in, out);
    EXPECT_LT(out.length, in->length * 0.97);
    EXPECT_NEAR(out.length, round, 0.02 * round);
    for (const MeshPoint& p : out.points) {
      const Vec3d x = local_position(m, p);
      EXPECT_LT(x.z, 0.05) << "climbs the cone";
      if (std::abs(x.x - 0.5) < 0.15) EXPECT_GT(x.y, 0.6) << "left the path's side of the cone";
    }
  }
}

TEST(PathShortening, BorderIsAWall) {
  // An L-shaped piece of the plane: the corner [0.5, 1]^2 cut away. The way from one arm to
  // the other bends round the inner corner (0.5, 0.5).
  const TriangleMesh full = testing::grid(20);
  TriangleMesh m;
  m.positions = full.positions;
  for (const auto& t : full.triangles) {
    const Vec3d c =
        (Vec3d(m.positions[t[0]]) + Vec3d(m.positions[t[1]]) + Vec3d(m.positions[t[2]])) / 3.0;
    if (!(c.x > 0.5 && c.y > 0.5)) m.triangles.push_back(t);
  }
  const MeshAdjacency adj(m);
  const MeshPoint a = locate(m, 0.91, 0.27), b = locate(m, 0.23, 0.94);
  const MeshPath in = edge_path(m, a, b);
  const MeshPath out = shorten_path(m, adj, in);
  const Vec3d corner{0.5, 0.5, 0};
  const double expected =
      length(local_position(m, a) - corner) + length(corner - local_position(m, b));
  EXPECT_NEAR(out.length, expected, 1e-12 * expected);
  expect_bound_path(m, in, out);
}

TEST(PathShortening, DegenerateInputs) {
  const TriangleMesh m = irregular_grid(10, 3);
  const MeshAdjacency adj(m);
  {  // start and end in one triangle: the straight segment
    const MeshPath in{{{17, 0.2, 0.3}, {17, 0.5, 0.1}}, 0};
    const MeshPath out = shorten_path(m, adj, in);
    EXPECT_EQ(out.points, in.points);
    EXPECT_DOUBLE_EQ(out.length,
                     length(local_position(m, in.points[1]) - local_position(m, in.points[0])));
  }
  const MeshPoint a = locate(m, 0.17, 0.26), b = locate(m, 0.81, 0.72);
  const double straight = length(local_position(m, b) - local_position(m, a));
  {  // repeated points: zero-length segments at the start, at a vertex and at the end
    MeshPath in = edge_path(m, a, b);
    in.points.insert(in.points.begin() + 3, in.points[3]);
    in.points.insert(in.points.begin(), in.points.front());
    in.points.push_back(in.points.back());
    const MeshPath out = shorten_path(m, adj, in);
    EXPECT_NEAR(out.length, straight, 1e-12 * straight);
    expect_bound_path(m, in, out);
  }
  {  // start and end exactly on vertices (corners of their triangles)
    const auto& ta = m.triangles[static_cast<std::size_t>(a.triangle)];
    const auto& tb = m.triangles[static_cast<std::size_t>(b.triangle)];
    const MeshPoint va{a.triangle, 1, 0}, vb{b.triangle, 0, 1};
    const Vec3d pa(m.positions[ta[1]]), pb(m.positions[tb[2]]);
    const MeshPath in = edge_path(m, va, vb);
    const MeshPath out = shorten_path(m, adj, in);
    EXPECT_NEAR(out.length, length(pb - pa), 1e-12 * length(pb - pa));
    expect_bound_path(m, in, out);
    for (const MeshPoint& p : out.points)
      EXPECT_LT(distance_to_segment(local_position(m, p), pa, pb), 1e-12);
  }
  {  // a single point, and no rounds at all: nothing breaks
    const MeshPath one{{a}, 0};
    EXPECT_EQ(shorten_path(m, adj, one).points, one.points);
    const MeshPath in = edge_path(m, a, b);
    const MeshPath out = shorten_path(m, adj, in, 0);
    EXPECT_LE(out.length, in.length);
    expect_bound_path(m, in, out);
  }
}

}  // namespace
}  // namespace sketch
