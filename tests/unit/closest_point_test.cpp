// SPDX-License-Identifier: BSD-3-Clause
// Snap-to-surface: nearest points on one triangle, through a MeshBvh, and across a Scene.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <random>

#include "sketch/bvh/closest_point.h"
#include "sketch/bvh/mesh_bvh.h"
#include "sketch/strokes/scene.h"
#include "test_meshes.h"

namespace sketch {
namespace {

TEST(ClosestPoint, EachVoronoiRegionOfATriangle) {
  const Vec3d a{0, 0, 0}, b{2, 0, 0}, c{0, 2, 0};
  struct Case {
    Vec3d p, expected;
  };
  const Case cases[] = {
      {{-1, -1, 3}, a},                 // vertex a
      {{3, -0.5, 1}, b},                // vertex b
      {{-0.5, 3, -1}, c},               // vertex c
      {{1, -2, 0}, {1, 0, 0}},          // edge ab
      {{-2, 1, 0}, {0, 1, 0}},          // edge ac
      {{2, 2, 5}, {1, 1, 0}},           // edge bc
      {{0.5, 0.5, -4}, {0.5, 0.5, 0}},  // face
  };
  for (const Case& k : cases) {
    const ClosestPoint r = closest_on_triangle(k.p, a, b, c);
    EXPECT_LT(length(r.point - k.expected), 1e-15) << k.p.x << " " << k.p.y << " " << k.p.z;
    EXPECT_NEAR(r.distance2, dot(k.p - k.expected, k.p - k.expected), 1e-12);
    EXPECT_LT(length(a * (1 - r.b1 - r.b2) + b * r.b1 + c * r.b2 - r.point), 1e-15);
  }
}

TEST(ClosestPoint, BvhAnswersAsTestingEveryTriangle) {
  const TriangleMesh sphere = testing::uv_sphere(40, 80, 1.0f, {0.2f, -0.1f, 0.3f});
  const TriangleMesh soup = testing::triangle_soup(3000, 5);
  for (const TriangleMesh* mesh : {&sphere, &soup}) {
    const MeshBvh bvh(*mesh);
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u(-1.8, 1.8);
    for (int i = 0; i < 2000; ++i) {
      const Vec3d p{u(rng), u(rng), u(rng)};
      const auto got = bvh.closest_point(p);
      const auto want = closest_point_brute_force(*mesh, p);
      ASSERT_TRUE(got && want) << i;
      EXPECT_EQ(got->triangle, want->triangle) << i;
      EXPECT_EQ(got->distance2, want->distance2) << i;
      EXPECT_EQ(got->point, want->point) << i;
    }
  }
}

TEST(ClosestPoint, TiesGoToTheLowestTriangleAndLimitsHold) {
  const TriangleMesh grid = testing::grid(8);  // shared vertices and edges everywhere
  const MeshBvh bvh(grid);
  // Above every vertex of the grid: several triangles are equally near; the lowest id wins.
  for (const Vec3f& v : grid.positions) {
    const Vec3d p = Vec3d(v) + Vec3d{0, 0, 0.25};
    const auto got = bvh.closest_point(p);
    const auto want = closest_point_brute_force(grid, p);
    ASSERT_TRUE(got && want);
    EXPECT_EQ(got->triangle, want->triangle);
  }
  const Vec3d above = Vec3d(grid.positions[10]) + Vec3d{0, 0, 0.25};
  EXPECT_FALSE(bvh.closest_point(above, 0.2));
  EXPECT_TRUE(bvh.closest_point(above, 0.25));
  // A filter that refuses the nearest triangles makes the search look further.
  const auto nearest = bvh.closest_point(above);
  const auto other =
      bvh.closest_point(above, 10, [&](std::uint32_t k) { return k != nearest->triangle; });
  ASSERT_TRUE(other);
  EXPECT_NE(other->triangle, nearest->triangle);
  EXPECT_EQ(other->distance2, closest_point_brute_force(grid, above, 10, [&](std::uint32_t k) {
                                return k != nearest->triangle;
                              })->distance2);
}

TEST(Snap, NearestPointAcrossMovedMeshesInWorldCoordinates) {
  // Two spheres, one rotated, scaled and moved; the answer in the world must be what testing
  // every world triangle gives.
  auto a = std::make_shared<TriangleMesh>(testing::uv_sphere(24, 48));
  auto b = std::make_shared<TriangleMesh>(testing::uv_sphere(24, 48));
  const AffineTransform move = AffineTransform::translation({3, 0.5, -1}) *
                               AffineTransform::rotation({1, 2, 3}, 40) *
                               AffineTransform::scaling(1.7);
  Scene scene;
  scene.add_mesh(a);
  scene.add_mesh(b, move);
  scene.add_plane(DrawingPlane{});  // never snapped to
  TriangleMesh world_b = *b;
  for (Vec3f& v : world_b.positions)
    v = Vec3f(move.apply_point(Vec3d(v)));
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-2.5, 5.5);
  for (int i = 0; i < 500; ++i) {
    const Vec3d p{u(rng), u(rng) * 0.5, u(rng) * 0.5};
    const auto snapped = scene.snap(p);
    ASSERT_TRUE(snapped) << i;
    const auto on_a = closest_point_brute_force(*a, p);
    const auto on_b = closest_point_brute_force(world_b, p);
    const double want = std::sqrt(std::min(on_a->distance2, on_b->distance2));
    EXPECT_NEAR(snapped->residual, want, 1e-6) << i;  // world_b is rounded to floats
    EXPECT_EQ(snapped->hit.surface, on_a->distance2 <= on_b->distance2 ? 0 : 1) << i;
    EXPECT_NEAR(length(snapped->hit.point - p), snapped->residual, 1e-12);
    // The bound point is where its barycentrics say, on the surface it names.
    const auto again = scene.reattach(snapped->hit);
    ASSERT_TRUE(again);
    EXPECT_LT(length(again->point - snapped->hit.point), 1e-12);
    EXPECT_GE(dot(snapped->hit.normal, p - snapped->hit.point), -1e-12);  // faces the query
  }
}

TEST(Snap, DistanceAndNormalTests) {
  auto plate = std::make_shared<TriangleMesh>(testing::grid(4));  // z = 0, normal +-z
  auto wall = std::make_shared<TriangleMesh>(testing::grid(4));
  Scene scene;
  scene.add_mesh(plate);
  // The wall: the grid turned upright (normal along x) and moved to x = 0.3.
  scene.add_mesh(
      wall, AffineTransform::translation({0.3, 0, 0}) * AffineTransform::rotation({0, 1, 0}, -90));
  const Vec3d p{0.2, 0.1, 0.5};  // 0.1 from the wall, 0.5 above the plate
  auto snapped = scene.snap(p);
  ASSERT_TRUE(snapped);
  EXPECT_EQ(snapped->hit.surface, 1);
  EXPECT_NEAR(snapped->residual, 0.1, 1e-6);
  SnapOptions upright;
  upright.normal = {0, 0, 1};
  upright.max_normal_angle_deg = 30;
  snapped = scene.snap(p, upright);
  ASSERT_TRUE(snapped);
  EXPECT_EQ(snapped->hit.surface, 0);
  EXPECT_NEAR(snapped->residual, 0.5, 1e-6);
  SnapOptions near;
  near.max_distance = 0.05;
  EXPECT_FALSE(scene.snap(p, near));
  near.filter.only = {0};
  near.max_distance = 0.6;
  snapped = scene.snap(p, near);
  ASSERT_TRUE(snapped);
  EXPECT_EQ(snapped->hit.surface, 0);
}

TEST(Snap, GeoreferencedScanSnapsInDouble) {
  const Vec3d offset{512345.5, 4012345.25, 310.75};
  const TriangleMesh sphere = testing::uv_sphere(24, 48);
  std::vector<Vec3d> world;
  for (const Vec3f& v : sphere.positions)
    world.push_back(offset + Vec3d(v));
  auto mesh = std::make_shared<TriangleMesh>();
  mesh->triangles = sphere.triangles;
  set_world_positions(*mesh, world);
  Scene scene;
  scene.add_mesh(mesh);
  const Vec3d local{0.4, -1.3, 0.9};
  const auto snapped = scene.snap(offset + local);
  const auto want = closest_point_brute_force(sphere, local);
  ASSERT_TRUE(snapped && want);
  EXPECT_EQ(snapped->hit.triangle, want->triangle);
  EXPECT_LT(length(snapped->hit.point - offset - want->point), 1e-6);
}

}  // namespace
}  // namespace sketch
