// SPDX-License-Identifier: BSD-3-Clause
// The camera's moves (sketch/camera/camera_moves.h) against frames worked out by hand, and
// their invariants: an orthonormal frame, the eye's distance kept by an orbit, the box framed.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "sketch/camera/camera_moves.h"

namespace sketch {
namespace {

void expect_near(const Vec3d& a, const Vec3d& b, double eps = 1e-12) {
  EXPECT_NEAR(a.x, b.x, eps) << "x";
  EXPECT_NEAR(a.y, b.y, eps) << "y";
  EXPECT_NEAR(a.z, b.z, eps) << "z";
}

void expect_orthonormal_up(const Camera& c) {
  const Vec3d w = normalize(c.focal_point - c.position);
  EXPECT_NEAR(length(c.view_up), 1, 1e-12);
  EXPECT_NEAR(dot(c.view_up, w), 0, 1e-12);
}

/// Looking down -z at the origin from `distance`, 30 degrees, 400 x 300 pixels.
Camera front(double distance = 10) {
  return {.position = {0, 0, distance}, .viewport_width = 400, .viewport_height = 300};
}

WorldBounds box(const Vec3d& lower, const Vec3d& upper) {
  return {lower, upper};
}

TEST(CameraMoves, RotateAboutIsRightHanded) {
  expect_near(rotate_about({1, 0, 0}, {}, {0, 0, 1}, 90), {0, 1, 0});
  expect_near(rotate_about({1, 0, 0}, {}, {0, 0, 3}, -90), {0, -1, 0});
  expect_near(rotate_about({2, 1, 0}, {1, 1, 0}, {0, 1, 0}, 90), {1, 1, -1});
  expect_near(rotate_about({5, 6, 7}, {1, 2, 3}, {1, 1, 1}, 0), {5, 6, 7});
}

TEST(CameraMoves, OrbitByHand) {
  // Dragging 225 pixels left (dx = -225) turns the eye +90 degrees (right-handed) about the
  // view up +y, which takes it from +z to +x.
  const Camera left = orbit(front(), -225, 0);
  expect_near(left.position, {10, 0, 0}, 1e-12);
  expect_near(left.view_up, {0, 1, 0});
  expect_near(left.focal_point, {0, 0, 0});
  // Dragging 225 pixels down (dy = -225): 90 degrees about the camera's left (-x), which takes
  // the eye from +z to +y, looking down, with the view up now -z.
  const Camera down = orbit(front(), 0, -225);
  expect_near(down.position, {0, 10, 0}, 1e-12);
  expect_near(down.view_up, {0, 0, -1});
  // 10 pixels = 4 degrees.
  const Camera small = orbit(front(), -10, 0);
  const double a = 4 * std::numbers::pi / 180;
  expect_near(small.position, {10 * std::sin(a), 0, 10 * std::cos(a)});
}

TEST(CameraMoves, OrbitKeepsTheDistanceAndAnOrthonormalFrame) {
  Camera c = front(7);
  c.focal_point = {1, -2, 3};
  c.position = {4, 2, 9};
  c.view_up = {0.3, 1, -0.2};  // not perpendicular yet
  for (int i = 0; i < 50; ++i) {
    const double before = length(c.position - c.focal_point);
    c = orbit(c, 13.0 * std::sin(i), -7.0 + i * 0.3);
    EXPECT_NEAR(length(c.position - c.focal_point), before, 1e-9 * before);
    EXPECT_EQ(c.focal_point, (Vec3d{1, -2, 3}));
    expect_orthonormal_up(c);
    const Camera::Frame f = c.frame();
    EXPECT_NEAR(dot(f.u, f.v), 0, 1e-12);
    EXPECT_NEAR(dot(f.u, f.w), 0, 1e-12);
    EXPECT_NEAR(length(cross(f.u, f.v) - (-f.w)), 0, 1e-12);  // right-handed: u x v = -w
  }
  // Back and forth returns the camera.
  const Camera there = orbit(front(), 40, 0);
  const Camera back = orbit(there, -40, 0);
  expect_near(back.position, front().position, 1e-12);
}

TEST(CameraMoves, PanMovesBothByPixelsAtTheFocalDepth) {
  // 30 degrees, 300 pixels high, 10 away: one pixel is 2 * 10 * tan(15 deg) / 300.
  const double pixel = 2 * 10 * std::tan(std::numbers::pi / 12) / 300;
  const Camera c = pan(front(), 30, -20);
  // Dragging right moves the camera left (the scene follows the pointer).
  expect_near(c.position, {-30 * pixel, 20 * pixel, 10});
  expect_near(c.focal_point, {-30 * pixel, 20 * pixel, 0});
  EXPECT_EQ(c.view_up, front().view_up);
  Camera flat = front();
  flat.parallel_projection = true;
  flat.parallel_scale = 3;
  expect_near(pan(flat, 50, 0).position, {-50 * 2 * 3.0 / 300, 0, 10});
}

TEST(CameraMoves, DollyDividesTheDistanceOrTheParallelScale) {
  const Camera c = dolly(front(), 2);
  expect_near(c.position, {0, 0, 5});
  EXPECT_EQ(c.focal_point, front().focal_point);
  expect_near(dolly(front(), 0.5).position, {0, 0, 20});
  EXPECT_EQ(dolly(front(), 0).position, front().position);
  EXPECT_EQ(dolly(front(), -1).position, front().position);
  Camera flat = front();
  flat.parallel_projection = true;
  flat.parallel_scale = 3;
  const Camera z = dolly(flat, 1.5);
  EXPECT_DOUBLE_EQ(z.parallel_scale, 2);
  EXPECT_EQ(z.position, flat.position);
}

TEST(CameraMoves, FrameBoundsFitsTheBoxsSphereInTheView) {
  // A 2 x 4 x 4 box: radius 3, centre (1, 2, 3). Looking down -z from a 30 degree view angle,
  // the eye is 3 / sin(15 deg) from the centre.
  Camera c = front();
  c.view_angle = 50;  // set back to 30
  const Camera f = frame_bounds(c, box({0, 0, 1}, {2, 4, 5}));
  const double d = 3 / std::sin(std::numbers::pi / 12);
  expect_near(f.focal_point, {1, 2, 3});
  expect_near(f.position, {1, 2, 3 + d}, 1e-12);
  EXPECT_EQ(f.view_angle, 30);
  EXPECT_DOUBLE_EQ(f.parallel_scale, 3);
  // Every corner is inside the view: its display point within the viewport.
  for (int k = 0; k < 8; ++k) {
    const Vec3d corner{k & 1 ? 2.0 : 0.0, k & 2 ? 4.0 : 0.0, k & 4 ? 5.0 : 1.0};
    const Vec3d p = f.to_display(corner);
    EXPECT_GE(p.x, 0);
    EXPECT_LE(p.x, f.viewport_width);
    EXPECT_GE(p.y, 0);
    EXPECT_LE(p.y, f.viewport_height);
    EXPECT_GT(p.z, 0);
  }
  // The view direction is kept.
  Camera tilted = front();
  tilted.position = {3, 4, 0};
  const Camera t = frame_bounds(tilted, box({-1, -1, -1}, {1, 1, 1}));
  expect_near(normalize(t.position - t.focal_point), {0.6, 0.8, 0});
  EXPECT_NEAR(length(t.position - t.focal_point), std::sqrt(3.0) / std::sin(std::numbers::pi / 12),
              1e-12);
}

TEST(CameraMoves, FrameBoundsInATallViewUsesTheHorizontalAngle) {
  Camera c = front();
  c.viewport_width = 150;
  c.viewport_height = 300;                                       // aspect 0.5
  const Camera f = frame_bounds(c, box({-3, 0, 0}, {3, 0, 0}));  // radius 3
  const double half = std::atan(std::tan(std::numbers::pi / 12) * 0.5);
  EXPECT_NEAR(f.position.z, 3 / std::sin(half), 1e-12);
  EXPECT_DOUBLE_EQ(f.parallel_scale, 6);
  // A single point counts as radius 0.5.
  const Camera p = frame_bounds(front(), box({1, 1, 1}, {1, 1, 1}));
  EXPECT_NEAR(p.position.z - 1, 0.5 / std::sin(std::numbers::pi / 12), 1e-12);
  // A view up along the view direction is replaced.
  Camera up = front();
  up.view_up = {0, 0, 1};
  const Camera u = frame_bounds(up, box({0, 0, 0}, {1, 1, 1}));
  EXPECT_EQ(u.view_up, (Vec3d{-1, 0, 0}));
}

TEST(CameraMoves, StandardViews) {
  const WorldBounds b = box({0, 0, 0}, {2, 2, 2});
  const Camera top = standard_view(front(), StandardView::top, b);
  EXPECT_EQ(top.focal_point, (Vec3d{1, 1, 1}));
  EXPECT_EQ(top.position, (Vec3d{1, 2, 1}));
  EXPECT_EQ(top.view_up, (Vec3d{0, 0, -1}));
  const Camera left = standard_view(front(), StandardView::left, WorldBounds{});
  EXPECT_EQ(left.position, (Vec3d{-1, 0, 0}));
  EXPECT_EQ(left.view_up, (Vec3d{0, 1, 0}));
  EXPECT_EQ(standard_view(front(), StandardView::back, b).position, (Vec3d{1, 1, 0}));
  EXPECT_EQ(standard_view(front(), StandardView::bottom, b).view_up, (Vec3d{0, 0, 1}));
  for (const StandardView v : {StandardView::front, StandardView::back, StandardView::left,
                               StandardView::right, StandardView::top, StandardView::bottom})
    expect_orthonormal_up(standard_view(front(), v, b));
}

}  // namespace
}  // namespace sketch
