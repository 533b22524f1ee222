// SPDX-License-Identifier: GPL-3.0-or-later
// What the geodesic tests share: meshes with known geodesics (a cube of grids, a sphere of
// near-equal triangles), snapping points onto them, and the check that a path is bound.
#pragma once

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <map>
#include <memory>

#include "geodesic/geodesic_path.h"
#include "sketch/strokes/scene.h"

namespace sketch::geodesic::testing {

/// The closed unit cube [0,1]^3, each face an n x n grid of quads split in two triangles.
inline TriangleMesh grid_cube(int n) {
  TriangleMesh m;
  std::map<std::array<int, 3>, std::uint32_t> index;
  const auto vertex = [&](std::array<int, 3> g) {
    auto [it, added] = index.try_emplace(g, static_cast<std::uint32_t>(m.positions.size()));
    if (added)
      m.positions.push_back(Vec3f{static_cast<float>(g[0]) / n, static_cast<float>(g[1]) / n,
                                  static_cast<float>(g[2]) / n});
    return it->second;
  };
  for (int axis = 0; axis < 3; ++axis)
    for (int side = 0; side < 2; ++side)
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
          const auto at = [&](int a, int b) {
            std::array<int, 3> g{};
            g[axis] = side * n;
            g[(axis + 1) % 3] = a;
            g[(axis + 2) % 3] = b;
            return vertex(g);
          };
          const std::uint32_t q[4] = {at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)};
          if (side == 1) {
            m.triangles.push_back({q[0], q[1], q[2]});
            m.triangles.push_back({q[0], q[2], q[3]});
          } else {
            m.triangles.push_back({q[0], q[2], q[1]});
            m.triangles.push_back({q[0], q[3], q[2]});
          }
        }
  return m;
}

/// A unit sphere: an octahedron whose faces are split into levels^2 triangles, with every
/// vertex pushed out onto the sphere (no poles of high valence, triangles of similar size).
inline TriangleMesh octa_sphere(int levels) {
  TriangleMesh m;
  std::map<std::array<long long, 3>, std::uint32_t> index;
  const Vec3d corners[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  const int faces[8][3] = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4},
                           {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
  const auto vertex = [&](const Vec3d& p) {
    // Shared edge points: key on the grid point before projection.
    const std::array<long long, 3> key{std::llround(p.x * levels), std::llround(p.y * levels),
                                       std::llround(p.z * levels)};
    auto [it, added] = index.try_emplace(key, static_cast<std::uint32_t>(m.positions.size()));
    if (added) m.positions.push_back(Vec3f(normalize(p)));
    return it->second;
  };
  for (const auto& f : faces) {
    const Vec3d a = corners[f[0]], b = corners[f[1]], c = corners[f[2]];
    const auto at = [&](int i, int j) {  // a + i/levels (b - a) + j/levels (c - a)
      return vertex(a + (b - a) * (static_cast<double>(i) / levels) +
                    (c - a) * (static_cast<double>(j) / levels));
    };
    for (int i = 0; i < levels; ++i)
      for (int j = 0; i + j < levels; ++j) {
        m.triangles.push_back({at(i, j), at(i + 1, j), at(i, j + 1)});
        if (i + j + 1 < levels)
          m.triangles.push_back({at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)});
      }
  }
  return m;
}

/// Two grid cubes 3 apart (two connected parts), then one degenerate triangle.
inline TriangleMesh two_cubes_apart() {
  TriangleMesh two = grid_cube(2);
  const TriangleMesh other = grid_cube(2);
  const auto offset = static_cast<std::uint32_t>(two.positions.size());
  for (const Vec3f& p : other.positions)
    two.positions.push_back(p + Vec3f{3, 0, 0});
  for (auto t : other.triangles)
    two.triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
  two.triangles.push_back({0, 0, 1});
  return two;
}

struct Fixture {
  std::shared_ptr<const TriangleMesh> mesh;
  Scene scene;
  explicit Fixture(TriangleMesh m) : mesh(std::make_shared<const TriangleMesh>(std::move(m))) {
    scene.add_mesh(mesh);
  }
  MeshPoint at(const Vec3d& p, Vec3d* snapped = nullptr) const {
    const auto s = scene.snap(p);
    EXPECT_TRUE(s.has_value());
    if (snapped) *snapped = s->hit.point;
    return {s->hit.triangle, s->hit.b1, s->hit.b2};
  }
};

/// Barycentrics of `q` in triangle k (least squares in its plane).
inline std::array<double, 3> barycentrics(const TriangleMesh& m, std::int64_t k, const Vec3d& q) {
  const auto& t = m.triangles[static_cast<std::size_t>(k)];
  const Vec3d a(m.positions[t[0]]), b(m.positions[t[1]]), c(m.positions[t[2]]);
  const Vec3d e1 = b - a, e2 = c - a, d = q - a;
  const double d11 = dot(e1, e1), d12 = dot(e1, e2), d22 = dot(e2, e2);
  const double r1 = dot(d, e1), r2 = dot(d, e2), det = d11 * d22 - d12 * d12;
  const double u = (d22 * r1 - d12 * r2) / det, v = (d11 * r2 - d12 * r1) / det;
  return {1 - u - v, u, v};
}

inline Vec3d point_of(const TriangleMesh& m, std::int64_t k, double b1, double b2) {
  const auto& t = m.triangles[static_cast<std::size_t>(k)];
  return Vec3d(m.positions[t[0]]) * (1 - b1 - b2) + Vec3d(m.positions[t[1]]) * b1 +
         Vec3d(m.positions[t[2]]) * b2;
}

/// Every point is its triangle's point at its barycentrics (within 1e-7 of the diagonal), and
/// each point before another lies on the later one's triangle (they share a triangle).
inline void expect_bound(const TriangleMesh& m, const GeodesicPath& p) {
  const double tol = 1e-7 * length(Vec3d(m.bounds().upper) - Vec3d(m.bounds().lower));
  ASSERT_GE(p.path.points.size(), 2u);
  double total = 0;
  for (std::size_t i = 0; i < p.path.points.size(); ++i) {
    const SurfaceHit& h = p.path.points[i];
    ASSERT_GE(h.triangle, 0);
    ASSERT_LT(h.triangle, static_cast<std::int64_t>(m.triangle_count()));
    EXPECT_GE(h.b1, -1e-12);
    EXPECT_GE(h.b2, -1e-12);
    EXPECT_LE(h.b1 + h.b2, 1 + 1e-12);
    EXPECT_LE(length(point_of(m, h.triangle, h.b1, h.b2) - h.point), tol) << "point " << i;
    if (i == 0) continue;
    const Vec3d& q = p.path.points[i - 1].point;
    const auto b = barycentrics(m, h.triangle, q);
    for (double x : b)
      EXPECT_GE(x, -1e-9) << "point " << i - 1 << " is off triangle of " << i;
    EXPECT_LE(length(point_of(m, h.triangle, b[1], b[2]) - q), tol) << "point " << i - 1;
    total += length(h.point - q);
  }
  EXPECT_NEAR(total, p.length, 1e-12 * (1 + total));
}

}  // namespace sketch::geodesic::testing
