// SPDX-License-Identifier: BSD-3-Clause
// Shared by the region tests: scenes, exact areas, bound closed polylines of polygons on grids
// and of plane sections, a torus, and the checks every cut mesh must pass.
#pragma once

#include "sketch/annotations/region.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <map>
#include <memory>
#include <numbers>
#include <set>
#include <string>
#include <vector>

#include "../test_meshes.h"

namespace sketch::region_testing {

using Vec2 = std::array<double, 2>;

inline std::shared_ptr<Scene> scene_of(
    TriangleMesh mesh, const AffineTransform& transform = AffineTransform::identity()) {
  auto scene = std::make_shared<Scene>();
  scene->add_mesh(std::make_shared<const TriangleMesh>(std::move(mesh)), transform);
  return scene;
}

inline double triangle_area(const Vec3d& a, const Vec3d& b, const Vec3d& c) {
  return 0.5 * length(cross(b - a, c - a));
}

inline double mesh_area(const Scene& scene, int surface) {
  const TriangleMesh& m = scene.mesh(surface);
  const AffineTransform& place = scene.placement(surface);
  double area = 0;
  for (const auto& t : m.triangles)
    area += triangle_area(place.apply_point(Vec3d(m.positions[t[0]])),
                          place.apply_point(Vec3d(m.positions[t[1]])),
                          place.apply_point(Vec3d(m.positions[t[2]])));
  return area;
}

inline double polygon_area(const std::vector<Vec2>& p) {
  double a = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vec2 &u = p[i], &v = p[(i + 1) % p.size()];
    a += u[0] * v[1] - u[1] * v[0];
  }
  return std::abs(a) / 2;
}

// ---- Bound polylines of polygons on flat meshes (z = 0), independent of the path walk.

/// Barycentrics (b1, b2) of (x, y) in triangle k of a flat mesh.
inline Vec2 barycentrics(const TriangleMesh& m, std::size_t k, double x, double y) {
  const auto& t = m.triangles[k];
  const Vec3d a(m.positions[t[0]]), b(m.positions[t[1]]), c(m.positions[t[2]]);
  const double det = (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
  const double b1 = ((x - a.x) * (c.y - a.y) - (y - a.y) * (c.x - a.x)) / det;
  const double b2 = ((b.x - a.x) * (y - a.y) - (b.y - a.y) * (x - a.x)) / det;
  return {b1, b2};
}

inline bool contains(const TriangleMesh& m, std::size_t k, double x, double y) {
  const Vec2 b = barycentrics(m, k, x, y);
  return b[0] >= -1e-12 && b[1] >= -1e-12 && 1 - b[0] - b[1] >= -1e-12;
}

/// (x, y) bound to a triangle of the flat mesh that holds it and, when one does, `hint` too
/// (the midpoint of the piece the path takes next). Barycentrics within 1e-12 of 0 are 0.
inline SurfaceHit bind(const TriangleMesh& m, double x, double y, const Vec2& hint) {
  std::int64_t found = -1;
  for (std::size_t k = 0; k < m.triangle_count() && found < 0; ++k)
    if (contains(m, k, hint[0], hint[1]) && contains(m, k, x, y)) found = static_cast<int>(k);
  for (std::size_t k = 0; k < m.triangle_count() && found < 0; ++k)
    if (contains(m, k, x, y)) found = static_cast<int>(k);
  EXPECT_GE(found, 0) << "no triangle holds (" << x << ", " << y << ")";
  SurfaceHit h;
  h.surface = 0;
  h.triangle = found;
  Vec2 b = barycentrics(m, static_cast<std::size_t>(std::max<std::int64_t>(found, 0)), x, y);
  for (double& v : b)
    if (std::abs(v) < 1e-12) v = 0;
  if (std::abs(1 - b[0] - b[1]) < 1e-12) b[1] = 1 - b[0];
  h.b1 = b[0];
  h.b2 = b[1];
  h.point = {x, y, 0};
  return h;
}

/// The bound closed polyline of a polygon on grid(n) (or a grid with triangles removed): each
/// polygon edge cut where it crosses the grid lines x = i / n, y = j / n and the cells'
/// diagonals y - x = k / n, each point bound to the triangle of the piece that follows.
template <typename Bind>
SurfacePath polygon_path_by(const Bind& bind_point, int n, const std::vector<Vec2>& polygon) {
  SurfacePath path;
  path.closed = true;
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const Vec2 P = polygon[i], Q = polygon[(i + 1) % polygon.size()];
    const double dx = Q[0] - P[0], dy = Q[1] - P[1];
    std::vector<double> s{0.0};
    for (int k = -n; k <= 2 * n; ++k) {
      const double c = static_cast<double>(k) / n;
      if (dx != 0) s.push_back((c - P[0]) / dx);
      if (dy != 0) s.push_back((c - P[1]) / dy);
      if (dy - dx != 0) s.push_back((c - (P[1] - P[0])) / (dy - dx));
    }
    std::sort(s.begin(), s.end());
    std::vector<double> cuts;
    for (double v : s)
      if (v >= 0 && v < 1 - 1e-12 && (cuts.empty() || v - cuts.back() > 1e-12)) cuts.push_back(v);
    for (std::size_t k = 0; k < cuts.size(); ++k) {
      const double s0 = cuts[k], s1 = k + 1 < cuts.size() ? cuts[k + 1] : 1.0;
      const double sm = (s0 + s1) / 2;
      path.points.push_back(
          bind_point(P[0] + s0 * dx, P[1] + s0 * dy, Vec2{P[0] + sm * dx, P[1] + sm * dy}));
    }
  }
  return path;
}

inline SurfacePath polygon_path(const TriangleMesh& m, int n, const std::vector<Vec2>& polygon) {
  return polygon_path_by([&](double x, double y, const Vec2& hint) { return bind(m, x, y, hint); },
                         n, polygon);
}

// ---- Bound polylines of plane sections of closed meshes.

/// The loop where the plane dot(normal, p) = offset meets the mesh (no vertex on the plane),
/// from the first crossed triangle whose centroid passes `start`; each edge point bound,
/// alternately, to the triangle the loop leaves and to the one it enters.
template <typename Start>
SurfacePath plane_section(const TriangleMesh& m, const Vec3d& normal, double offset, Start start) {
  std::vector<double> d(m.positions.size());
  for (std::size_t i = 0; i < d.size(); ++i)
    d[i] = dot(normal, Vec3d(m.positions[i])) - offset;
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::vector<std::size_t>> edges;
  const auto key = [](std::uint32_t a, std::uint32_t b) {
    return std::pair{std::min(a, b), std::max(a, b)};
  };
  for (std::size_t k = 0; k < m.triangle_count(); ++k)
    for (int e = 0; e < 3; ++e)
      edges[key(m.triangles[k][e], m.triangles[k][(e + 1) % 3])].push_back(k);
  const auto crossed = [&](std::size_t k, int e) {
    return (d[m.triangles[k][e]] > 0) != (d[m.triangles[k][(e + 1) % 3]] > 0);
  };
  std::size_t first = m.triangle_count();
  for (std::size_t k = 0; k < m.triangle_count() && first == m.triangle_count(); ++k) {
    const auto& t = m.triangles[k];
    const Vec3d c =
        (Vec3d(m.positions[t[0]]) + Vec3d(m.positions[t[1]]) + Vec3d(m.positions[t[2]])) / 3.0;
    if ((crossed(k, 0) || crossed(k, 1)) && start(c)) first = k;
  }
  SurfacePath path;
  path.closed = true;
  if (first == m.triangle_count()) return path;
  std::size_t tri = first;
  int entered = crossed(first, 0) ? 0 : 1;
  for (int step = 0; step < 1000000; ++step) {
    int exit = 0;
    while (exit == entered || !crossed(tri, exit))
      ++exit;
    const auto& t = m.triangles[tri];
    const std::uint32_t u = t[exit], w = t[(exit + 1) % 3];
    const double s = d[u] / (d[u] - d[w]);  // from u to w
    const auto& across = edges[key(u, w)];
    const std::size_t next = across[0] == tri ? across[1] : across[0];
    const std::size_t bound = step % 2 == 0 ? tri : next;
    const auto& bt = m.triangles[bound];
    std::array<double, 3> wts{0, 0, 0};
    for (int c = 0; c < 3; ++c) {
      if (bt[c] == u) wts[c] = 1 - s;
      if (bt[c] == w) wts[c] = s;
    }
    SurfaceHit h;
    h.surface = 0;
    h.triangle = static_cast<std::int64_t>(bound);
    h.b1 = wts[1];
    h.b2 = wts[2];
    path.points.push_back(h);
    const auto& nt = m.triangles[next];
    for (int e = 0; e < 3; ++e)
      if (key(nt[e], nt[(e + 1) % 3]) == key(u, w)) entered = e;
    tri = next;
    if (tri == first) break;
  }
  return path;
}

/// A torus about the z axis: `nu` steps around the axis, `nv` around the tube.
inline TriangleMesh torus(int nu, int nv, double major, double minor) {
  TriangleMesh m;
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) {
      const double u = 2 * std::numbers::pi * i / nu, v = 2 * std::numbers::pi * j / nv;
      m.positions.push_back(
          Vec3f(Vec3d{(major + minor * std::cos(v)) * std::cos(u),
                      (major + minor * std::cos(v)) * std::sin(u), minor * std::sin(v)}));
    }
  const auto id = [&](int i, int j) {
    return static_cast<std::uint32_t>((i % nu) * nv + (j % nv));
  };
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) {
      m.triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      m.triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  return m;
}

// ---- Checks of a cut mesh.

/// Every piece nonzero, no duplicates, valid ids, each mesh triangle's pieces sum to it, the
/// inside pieces sum to the region, no T-junction (every edge has at most two pieces, and the
/// open edges are the mesh's own), and the edges between inside and outside pieces are the
/// curve (their length is the perimeter).
inline void expect_valid_cut(const Scene& scene, const Region& region) {
  const CutMesh& cut = region.cut;
  const TriangleMesh& m = scene.mesh(region.surface);
  const AffineTransform& place = scene.placement(region.surface);
  ASSERT_EQ(cut.triangles.size(), cut.inside.size());
  ASSERT_EQ(cut.triangles.size(), cut.source_triangle.size());
  ASSERT_GE(cut.points.size(), m.positions.size());
  std::vector<double> pieces(m.triangle_count(), 0);
  std::set<std::array<std::uint32_t, 3>> seen;
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::vector<std::size_t>> edges;
  double inside = 0;
  for (std::size_t i = 0; i < cut.triangles.size(); ++i) {
    auto t = cut.triangles[i];
    for (std::uint32_t v : t)
      ASSERT_LT(v, cut.points.size());
    ASSERT_LT(cut.source_triangle[i], m.triangle_count());
    const double a = triangle_area(cut.points[t[0]], cut.points[t[1]], cut.points[t[2]]);
    const auto& s = m.triangles[cut.source_triangle[i]];
    const double whole = triangle_area(place.apply_point(Vec3d(m.positions[s[0]])),
                                       place.apply_point(Vec3d(m.positions[s[1]])),
                                       place.apply_point(Vec3d(m.positions[s[2]])));
    EXPECT_GT(a, 1e-12 * whole) << "piece " << i << " of triangle " << cut.source_triangle[i];
    // Same winding as the source triangle.
    const Vec3d n = cross(cut.points[t[1]] - cut.points[t[0]], cut.points[t[2]] - cut.points[t[0]]);
    const Vec3d ns =
        cross(cut.points[s[1]] - cut.points[s[0]], cut.points[s[2]] - cut.points[s[0]]);
    EXPECT_GT(dot(n, ns), 0) << "piece " << i << " is flipped";
    pieces[cut.source_triangle[i]] += a;
    if (cut.inside[i]) inside += a;
    for (int e = 0; e < 3; ++e)
      edges[{std::min(t[e], t[(e + 1) % 3]), std::max(t[e], t[(e + 1) % 3])}].push_back(i);
    std::sort(t.begin(), t.end());
    EXPECT_TRUE(seen.insert(t).second) << "duplicate piece " << i;
  }
  for (std::size_t k = 0; k < m.triangle_count(); ++k) {
    const auto& s = m.triangles[k];
    const double whole = triangle_area(place.apply_point(Vec3d(m.positions[s[0]])),
                                       place.apply_point(Vec3d(m.positions[s[1]])),
                                       place.apply_point(Vec3d(m.positions[s[2]])));
    EXPECT_NEAR(pieces[k], whole, 1e-9 * whole) << "triangle " << k;
  }
  EXPECT_NEAR(inside, region.area, 1e-9 * region.area);
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> mesh_edges;
  for (const auto& s : m.triangles)
    for (int e = 0; e < 3; ++e)
      ++mesh_edges[{std::min(s[e], s[(e + 1) % 3]), std::max(s[e], s[(e + 1) % 3])}];
  std::size_t mesh_open = 0, cut_open = 0;
  for (const auto& [e, count] : mesh_edges)
    mesh_open += count == 1;
  double between = 0;
  for (const auto& [e, users] : edges) {
    EXPECT_LE(users.size(), 2u) << "edge " << e.first << "-" << e.second;
    cut_open += users.size() == 1;
    if (users.size() == 2 && cut.inside[users[0]] != cut.inside[users[1]])
      between += length(cut.points[e.second] - cut.points[e.first]);
  }
  EXPECT_EQ(cut_open, mesh_open) << "a T-junction, or a piece missing";
  EXPECT_NEAR(between, region.perimeter, 1e-9 * region.perimeter);
}

inline std::string error_of(const Scene& scene, const SurfacePath& path,
                            const RegionSide& side = {}) {
  try {
    cut_region(scene, path, side);
  } catch (const RegionError& e) {
    return e.what();
  }
  return "no error";
}

// A generic non-convex polygon, its vertices off the grid lines.
const std::vector<Vec2> kArrow{{0.213, 0.171}, {0.781, 0.237}, {0.693, 0.512}, {0.871, 0.833},
                               {0.452, 0.611}, {0.137, 0.874}, {0.338, 0.447}};

}  // namespace sketch::region_testing
