// SPDX-License-Identifier: BSD-3-Clause
// Shared by the surface path tests (walks, traced strokes, closing): grid points with exact
// bindings and the checks every bound polyline must pass.
#pragma once

#include "sketch/annotations/surface_path.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "../test_meshes.h"
#include "sketch/strokes/drawn_stroke.h"

namespace sketch::path_testing {

constexpr std::uint32_t kNo = MeshAdjacency::kNoTriangle;

/// The point (x, y) of testing::grid(n), bound to its triangle with exact barycentrics.
inline SurfaceHit grid_point(const Scene& scene, int surface, int n, double x, double y) {
  const int i = std::min(static_cast<int>(std::floor(x * n)), n - 1);
  const int j = std::min(static_cast<int>(std::floor(y * n)), n - 1);
  const double u = x * n - i, v = y * n - j;
  SurfaceHit h;
  h.surface = surface;
  h.triangle = 2 * (j * n + i) + (v > u ? 1 : 0);
  if (v > u) {  // upper: (i,j) (i+1,j+1) (i,j+1)
    h.b1 = u;
    h.b2 = v - u;
  } else {  // lower: (i,j) (i+1,j) (i+1,j+1)
    h.b1 = u - v;
    h.b2 = v;
  }
  SurfaceHit placed = *scene.reattach(h);
  placed.normal = {0, 0, 1};
  return placed;
}

inline double distance_to_segment(const Vec3d& p, const Vec3d& a, const Vec3d& b) {
  const Vec3d ab = b - a;
  const double t = std::clamp(dot(p - a, ab) / dot(ab, ab), 0.0, 1.0);
  return length(p - (a + ab * t));
}

/// The corner opposite which a point's barycentric is exactly 0 (-1: none), as an edge: edge e
/// runs from corner e to corner e + 1, opposite corner e + 2.
inline int edge_of(const SurfaceHit& h) {
  if (h.b2 == 0) return 0;
  if (1 - h.b1 - h.b2 == 0) return 1;
  if (h.b1 == 0) return 2;
  return -1;
}

/// Whether `p` lies in triangle `k` of the scene's mesh (world, within `tolerance`).
inline bool in_triangle(const Scene& scene, int surface, std::int64_t k, const Vec3d& p,
                        double tolerance) {
  SurfaceHit h;
  h.surface = surface;
  h.triangle = k;
  const Vec3d a = scene.reattach(h)->point;
  h.b1 = 1;
  const Vec3d b = scene.reattach(h)->point;
  h.b1 = 0;
  h.b2 = 1;
  const Vec3d c = scene.reattach(h)->point;
  // Barycentrics of p's projection onto the triangle's plane.
  const Vec3d e1 = b - a, e2 = c - a, q = p - a;
  const double d11 = dot(e1, e1), d12 = dot(e1, e2), d22 = dot(e2, e2);
  const double q1 = dot(q, e1), q2 = dot(q, e2), det = d11 * d22 - d12 * d12;
  const double u = (d22 * q1 - d12 * q2) / det, v = (d11 * q2 - d12 * q1) / det;
  const Vec3d on = a + e1 * u + e2 * v;
  return u >= -tolerance && v >= -tolerance && u + v <= 1 + tolerance &&
         length(p - on) <= tolerance;
}

/// Consecutive points of a walk share a triangle. Strictly: each crossing is bound to the
/// triangle it leaves, so the point after it is bound to the triangle across its edge (the
/// last point may be `to` after its copy bound there). Geometrically: every segment lies in
/// the triangle its end point is bound to.
inline ::testing::AssertionResult consecutive_share_triangles(
    const Scene& scene, const std::vector<SurfaceHit>& points) {
  const MeshAdjacency& adj = scene.adjacency(points.front().surface);
  for (std::size_t k = 0; k + 1 < points.size(); ++k) {
    const SurfaceHit& a = points[k];
    const SurfaceHit& b = points[k + 1];
    // The walk may leave its first point from a triangle across the edge (or around the
    // vertex) it lies within 1e-9 (barycentric) of.
    if (!in_triangle(scene, b.surface, b.triangle, a.point, k == 0 ? 1e-8 : 1e-9))
      return ::testing::AssertionFailure()
             << "point " << k << " is not in the triangle " << b.triangle << " of point " << k + 1;
    if (k == 0 || k + 2 == points.size() || a.triangle == b.triangle) continue;
    // A crossing on a vertex lies on two edges. Across an edge of three or more triangles
    // (no neighbour in the adjacency), the next triangle is one of the others on that edge.
    const std::array<bool, 3> on{a.b2 == 0, 1 - a.b1 - a.b2 == 0, a.b1 == 0};
    const auto& ta = scene.mesh(a.surface).triangles[static_cast<std::size_t>(a.triangle)];
    const auto& tb = scene.mesh(b.surface).triangles[static_cast<std::size_t>(b.triangle)];
    const auto has = [&](std::uint32_t v) {
      return std::find(tb.begin(), tb.end(), v) != tb.end();
    };
    bool across = false;
    for (int e = 0; e < 3; ++e) {
      const std::uint32_t n = adj.neighbour(static_cast<std::size_t>(a.triangle), e);
      across = across || (on[e] && (n == static_cast<std::uint32_t>(b.triangle) ||
                                    (n == kNo && has(ta[static_cast<std::size_t>(e)]) &&
                                     has(ta[(static_cast<std::size_t>(e) + 1) % 3]))));
    }
    // A point inside a triangle may be followed by itself bound to a copy of that triangle
    // (the same three vertices: a scan's doubled face).
    across = across || (has(ta[0]) && has(ta[1]) && has(ta[2]));
    if (!across)
      return ::testing::AssertionFailure()
             << "crossing " << k << " (triangle " << a.triangle
             << ") is not followed by the triangle across, but by " << b.triangle;
  }
  return ::testing::AssertionSuccess();
}

inline double polyline_length(const std::vector<SurfaceHit>& points) {
  double total = 0;
  for (std::size_t k = 1; k < points.size(); ++k)
    total += length(points[k].point - points[k - 1].point);
  return total;
}

struct GridScene {
  explicit GridScene(int n_) : n(n_) {
    surface = scene.add_mesh(std::make_shared<TriangleMesh>(testing::grid(n)));
  }
  SurfaceHit at(double x, double y) const { return grid_point(scene, surface, n, x, y); }
  int n;
  Scene scene;
  int surface = 0;
};

/// How many grid lines (vertical, horizontal and diagonal x - y = k / n) the open segment
/// a-b crosses strictly inside, none at a vertex.
inline int lines_crossed(int n, const Vec3d& a, const Vec3d& b) {
  const auto between = [](double p, double q) {
    return static_cast<int>(std::abs(std::floor(q) - std::floor(p)));
  };
  return between(a.x * n, b.x * n) + between(a.y * n, b.y * n) +
         between((a.x - a.y) * n, (b.x - b.y) * n);
}

}  // namespace sketch::path_testing
