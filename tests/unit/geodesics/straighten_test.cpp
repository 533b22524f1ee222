// SPDX-License-Identifier: BSD-3-Clause
// straighten(): a wavy curve on a sphere pulled taut becomes the great circle between its ends;
// the result stays bound to the mesh; what cannot be straightened says why.
#include "sketch/geodesics/straighten.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <numbers>

#include "../test_meshes.h"
#include "sketch/bvh/closest_point.h"

namespace sketch {
namespace {

/// A curve on the sphere from (theta, phi) = (1.0, 0) to (1.0, 1.6) that waves up and down
/// (theta +- 0.15, three times), as a bound path: the nearest surface point of each sample.
SurfacePath wavy_curve(const Scene& scene) {
  SurfacePath path;
  const int n = 200;
  for (int i = 0; i <= n; ++i) {
    const double t = static_cast<double>(i) / n;
    const double theta = 1.0 + 0.15 * std::sin(3 * 2 * std::numbers::pi * t);
    const double phi = 1.6 * t;
    const Vec3d p{std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi),
                  std::cos(theta)};
    path.points.push_back(scene.snap(p)->hit);
  }
  return path;
}

TEST(Straighten, AWavyCurveOnASphereBecomesTheGreatCircleBetweenItsEnds) {
  Scene scene;
  const auto mesh = std::make_shared<const TriangleMesh>(testing::uv_sphere(64, 128));
  scene.add_mesh(mesh, AffineTransform::scaling(2));  // world lengths go through the placement
  const SurfacePath wavy = wavy_curve(scene);
  // The samples are joined straight here (not walked over the triangles between them), so
  // consecutive points need not share a triangle: straighten must still follow them.
  const SurfacePath taut = straighten(scene, wavy);
  const Vec3d a = wavy.points.front().point, b = wavy.points.back().point;
  const double arc = 2 * std::acos(dot(normalize(a), normalize(b)));  // radius 2
  EXPECT_LT(taut.length(), wavy.length());
  EXPECT_NEAR(taut.length(), arc, 0.005 * arc);
  EXPECT_GE(taut.length(), length(b - a));
  EXPECT_LE(length(taut.points.front().point - a), 1e-12);
  EXPECT_LE(length(taut.points.back().point - b), 1e-12);
  // Bound: every point is its triangle's point at its barycentrics, on the (scaled) mesh.
  for (const SurfaceHit& h : taut.points) {
    EXPECT_EQ(h.surface, 0);
    const auto& t = mesh->triangles[static_cast<std::size_t>(h.triangle)];
    const Vec3d p = (Vec3d(mesh->positions[t[0]]) * (1 - h.b1 - h.b2) +
                     Vec3d(mesh->positions[t[1]]) * h.b1 + Vec3d(mesh->positions[t[2]]) * h.b2) *
                    2.0;
    EXPECT_LE(length(p - h.point), 1e-9);
  }
}

TEST(Straighten, ClosedCurvesPlanesAndMixedSurfacesAreRefused) {
  Scene scene;
  scene.add_mesh(std::make_shared<const TriangleMesh>(testing::uv_sphere(16, 32)));
  const int plane = scene.add_plane(DrawingPlane{});
  SurfacePath closed = wavy_curve(scene);
  closed.closed = true;
  EXPECT_THROW(straighten(scene, closed), PathError);
  SurfacePath one;
  one.points.push_back(closed.points[0]);
  EXPECT_THROW(straighten(scene, one), PathError);
  SurfacePath mixed = wavy_curve(scene);
  mixed.points[5].surface = plane;
  mixed.points[5].triangle = -1;
  EXPECT_THROW(straighten(scene, mixed), PathError);
  SurfacePath on_plane;
  for (int i = 0; i < 3; ++i) {
    SurfaceHit h;
    h.surface = plane;
    h.point = {static_cast<double>(i), 0, 0};
    on_plane.points.push_back(h);
  }
  try {
    straighten(scene, on_plane);
    ADD_FAILURE() << "a curve on a plane was straightened";
  } catch (const PathError& e) {
    EXPECT_STREQ(e.what(), "the curve is not on a mesh");
  }
}

}  // namespace
}  // namespace sketch
