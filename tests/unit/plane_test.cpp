// SPDX-License-Identifier: BSD-3-Clause
#include "sketch/geometry/plane.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace sketch {
namespace {

TEST(Plane, InfinitePlaneHit) {
  const DrawingPlane p{{0, 0, 2}, {0, 0, 5}};
  const auto t = intersect_plane({{1, 1, 0}, normalize(Vec3d{1, 0, 1})}, p);
  ASSERT_TRUE(t);
  const Vec3d hit = RayD{{1, 1, 0}, normalize(Vec3d{1, 0, 1})}.at(*t);
  EXPECT_NEAR(hit.z, 2, 1e-12);
  EXPECT_NEAR(hit.x, 3, 1e-12);
}

TEST(Plane, ParallelAndBehindMiss) {
  const DrawingPlane p{{0, 0, 2}, {0, 0, 1}};
  EXPECT_FALSE(intersect_plane({{0, 0, 0}, {1, 0, 0}}, p));
  EXPECT_FALSE(intersect_plane({{0, 0, 2}, {1, 0, 0}}, p));  // in the plane
  EXPECT_FALSE(intersect_plane({{0, 0, 0}, {0, 0, -1}}, p));
  EXPECT_TRUE(intersect_plane({{0, 0, 3}, {0, 0, -1}}, p));  // either side works
}

TEST(Plane, BoundedRectangle) {
  DrawingPlane p{{0, 0, 0}, {0, 0, 1}, {1, 1, 0}, 2.0, 1.0};
  ASSERT_TRUE(p.bounded());
  Vec3d u, v;
  p.axes(u, v);
  EXPECT_NEAR(dot(u, normalize(Vec3d{1, 1, 0})), 1, 1e-12);
  const Vec3d inside = u * 1.9 + v * 0.9;
  const Vec3d outside = u * 2.1;
  EXPECT_TRUE(intersect_plane({inside + Vec3d{0, 0, 1}, {0, 0, -1}}, p));
  EXPECT_FALSE(intersect_plane({outside + Vec3d{0, 0, 1}, {0, 0, -1}}, p));
  EXPECT_FALSE(intersect_plane({v * 1.1 + Vec3d{0, 0, 1}, {0, 0, -1}}, p));
}

}  // namespace
}  // namespace sketch

namespace sketch {
namespace {

TEST(PlaneFit, RecoversANoisyPlane) {
  const Vec3d n = normalize(Vec3d{1, 2, 3});
  Vec3d u, v;
  DrawingPlane{{0, 0, 0}, n}.axes(u, v);
  std::vector<Vec3d> pts;
  for (int i = 0; i < 200; ++i) {
    const double a = std::sin(i * 1.7) * 3, b = std::cos(i * 0.9) * 2;
    const double noise = 1e-4 * std::sin(i * 12.9898);
    pts.push_back(Vec3d{1, 1, 1} + u * a + v * b + n * noise);
  }
  const DrawingPlane p = fit_plane(pts);
  EXPECT_NEAR(std::abs(dot(normalize(p.normal), n)), 1.0, 1e-6);
  EXPECT_NEAR(dot(p.point - Vec3d{1, 1, 1}, n), 0, 1e-4);
}

TEST(PlaneFit, RejectsCollinearAndTooFewPoints) {
  const std::vector<Vec3d> line = {{0, 0, 0}, {1, 1, 1}, {2, 2, 2}, {3, 3, 3}};
  EXPECT_THROW(fit_plane(line), std::invalid_argument);
  const std::vector<Vec3d> two = {{0, 0, 0}, {1, 0, 0}};
  EXPECT_THROW(fit_plane(two), std::invalid_argument);
}

}  // namespace
}  // namespace sketch
