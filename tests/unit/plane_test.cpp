#include "sketch/plane.h"

#include <gtest/gtest.h>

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
