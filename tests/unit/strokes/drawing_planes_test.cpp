// SPDX-License-Identifier: BSD-3-Clause
// Making drawing planes (sketch/geometry/plane_construction.h) and fitting one to a stroke
// (sketch/strokes/stroke_plane.h), checked against planes worked out by hand.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "sketch/geometry/plane_construction.h"
#include "sketch/strokes/stroke_plane.h"

namespace sketch {
namespace {

void expect_near(const Vec3d& a, const Vec3d& b, double eps = 1e-12) {
  EXPECT_NEAR(a.x, b.x, eps);
  EXPECT_NEAR(a.y, b.y, eps);
  EXPECT_NEAR(a.z, b.z, eps);
}

WorldBounds box(const Vec3d& lower, const Vec3d& upper) {
  return {lower, upper};
}

TEST(DrawingPlanes, ANewDocumentsPlaneIsHorizontalThroughTheMiddleOfTheScene) {
  const DrawingPlane p = default_plane(box({-1, 2, 3}, {3, 4, 7}));
  EXPECT_EQ(p.point, (Vec3d{1, 3, 5}));
  EXPECT_EQ(p.normal, (Vec3d{0, 0, 1}));
  EXPECT_FALSE(p.bounded());
  EXPECT_EQ(default_plane(WorldBounds{}).point, (Vec3d{0, 0, 0}));
  EXPECT_EQ(new_plane_point(WorldBounds{}), (Vec3d{0, 0, 0}));
  EXPECT_EQ(new_plane_point(box({2, 2, 2}, {2, 2, 2})), (Vec3d{2, 2, 2}));
}

TEST(DrawingPlanes, TurningAndMovingKeepTheRest) {
  DrawingPlane p;
  p.point = {1, 2, 3};
  p.normal = {0, 0, 2};
  p.u_axis = {0, 1, 0};
  p.half_width = 4;
  p.half_height = 5;
  const DrawingPlane turned = with_normal(p, {1, 0, 0});
  EXPECT_EQ(turned.normal, (Vec3d{1, 0, 0}));
  EXPECT_EQ(turned.point, p.point);
  EXPECT_EQ(turned.u_axis, p.u_axis);
  EXPECT_EQ(turned.half_width, 4);
  const DrawingPlane moved = through_point(p, {-7, 8, 9});
  EXPECT_EQ(moved.point, (Vec3d{-7, 8, 9}));
  EXPECT_EQ(moved.normal, p.normal);
  EXPECT_EQ(moved.half_height, 5);
}

TEST(DrawingPlanes, FacingTheViewPointsBackAtTheEye) {
  const DrawingPlane p = facing_view({1, 1, 1}, {0, -3, 4});
  EXPECT_EQ(p.point, (Vec3d{1, 1, 1}));
  expect_near(p.normal, {0, 0.6, -0.8});
}

TEST(DrawingPlanes, AlongASurfaceNormalContainsItAndFacesTheViewAsWellAsItCan) {
  // Surface normal +z; looking down (0, 1, -1): the plane stands upright, facing -y.
  const DrawingPlane p = along_surface_normal({2, 0, 0}, {0, 0, 5}, {0, 1, -1}, {1, 0, 0});
  EXPECT_EQ(p.point, (Vec3d{2, 0, 0}));
  expect_near(p.normal, {0, 1, 0});
  expect_near(p.u_axis, {0, 0, 1});
  EXPECT_NEAR(dot(p.normal, p.u_axis), 0, 1e-12);
  // Looking straight along the surface normal: the camera's right vector is the normal.
  const DrawingPlane down = along_surface_normal({0, 0, 0}, {0, 0, 1}, {0, 0, -2}, {0, 3, 0});
  expect_near(down.normal, {0, 1, 0});
  expect_near(down.u_axis, {0, 0, 1});
}

TEST(DrawingPlanes, TheHandleIsPlacedInTheSceneOrAroundThePlane) {
  const WorldBounds scene = box({0, 0, 0}, {10, 20, 30});
  DrawingPlane p;
  p.point = {100, 100, 100};
  const WorldBounds b = plane_handle_bounds(p, scene);
  EXPECT_EQ(b.lower, scene.lower);
  EXPECT_EQ(b.upper, scene.upper);
  const WorldBounds around = plane_handle_bounds(p, WorldBounds{});
  EXPECT_EQ(around.lower, (Vec3d{99, 99, 99}));
  EXPECT_EQ(around.upper, (Vec3d{101, 101, 101}));
}

TEST(DrawingPlanes, FittedToAStrokeUsesItsPlacedPointsOnly) {
  // Placed points on the plane z = x + 1 (normal along (-1, 0, 1)), with misses between them
  // that would be far off it if they counted.
  ProjectedStroke stroke;
  for (int i = 0; i < 12; ++i) {
    if (i % 3 == 2) {
      stroke.points.emplace_back();
      continue;
    }
    SurfaceHit h;
    h.point = {i * 0.5, std::sin(i * 1.0) * 3, i * 0.5 + 1};
    stroke.points.push_back(h);
  }
  const DrawingPlane p = fit_plane_to_stroke(stroke);
  const Vec3d n = normalize(p.normal);
  EXPECT_NEAR(std::abs(dot(n, normalize(Vec3d{-1, 0, 1}))), 1, 1e-9);
  for (const auto& h : stroke.points)
    if (h) EXPECT_NEAR(dot(h->point - p.point, n), 0, 1e-9);
  // Two placed points do not make a plane, however many samples missed.
  ProjectedStroke two;
  two.points.resize(10);
  two.points[3] = SurfaceHit{};
  two.points[7] = SurfaceHit{};
  two.points[7]->point = {1, 0, 0};
  EXPECT_THROW(fit_plane_to_stroke(two), std::invalid_argument);
}

}  // namespace
}  // namespace sketch
