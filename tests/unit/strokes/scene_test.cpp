#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "sketch/affine_transform.h"
#include "sketch/scene.h"
#include "strokes_test_support.h"

namespace sketch {
namespace {

using testing::grid_mesh;

TEST(AffineTransform, InverseAndNormals) {
  const AffineTransform t = AffineTransform::translation({1, 2, 3}) *
                            AffineTransform::rotation({1, 1, 0}, 33) *
                            AffineTransform::scaling(2.5);
  const AffineTransform inv = t.inverse();
  const Vec3d p{0.3, -0.7, 2};
  const Vec3d back = inv.apply_point(t.apply_point(p));
  EXPECT_NEAR(length(back - p), 0, 1e-12);
  // A normal stays perpendicular to transformed tangents.
  const Vec3d a{1, 0, 0}, b{0, 1, 0};
  const Vec3d n = t.apply_normal(cross(a, b));
  EXPECT_NEAR(dot(n, t.apply_vector(a)), 0, 1e-12);
  EXPECT_NEAR(dot(n, t.apply_vector(b)), 0, 1e-12);
  EXPECT_GT(dot(n, cross(t.apply_vector(a), t.apply_vector(b))), 0);
  AffineTransform singular = AffineTransform::scaling(0);
  EXPECT_THROW(singular.inverse(), std::invalid_argument);
}

TEST(Scene, ClosestHitAcrossMeshesAndPlanes) {
  Scene scene;
  const int grid = scene.add_mesh(grid_mesh(4, 1), AffineTransform::translation({0, 0, 0.5}));
  DrawingPlane floor;
  floor.point = {0, 0, -1};
  const int plane = scene.add_plane(floor);
  EXPECT_EQ(grid, 0);
  EXPECT_EQ(plane, 1);
  const RayD down{{0.1, 0.2, 5}, {0, 0, -1}};
  auto hit = scene.intersect(down);
  ASSERT_TRUE(hit);
  EXPECT_EQ(hit->surface, grid);
  EXPECT_NEAR(hit->point.z, 0.5, 1e-6);
  EXPECT_NEAR(hit->t, 4.5, 1e-5);
  EXPECT_GE(hit->triangle, 0);
  EXPECT_NEAR(hit->normal.z, 1, 1e-12);  // faces the ray's origin
  // Outside the grid only the plane is there.
  auto beside = scene.intersect({{3, 0, 5}, {0, 0, -1}});
  ASSERT_TRUE(beside);
  EXPECT_EQ(beside->surface, plane);
  EXPECT_EQ(beside->triangle, -1);
  // Filters.
  auto only_plane = scene.intersect(down, SurfaceFilter::planes_only());
  ASSERT_TRUE(only_plane);
  EXPECT_EQ(only_plane->surface, plane);
  SurfaceFilter chosen;
  chosen.only = {plane};
  EXPECT_EQ(scene.intersect(down, chosen)->surface, plane);
  EXPECT_FALSE(scene.intersect({{3, 0, 5}, {0, 0, -1}}, SurfaceFilter::meshes_only()));
  // From below the normal faces down.
  auto up = scene.intersect({{0.1, 0.2, 0}, {0, 0, 1}});
  ASSERT_TRUE(up);
  EXPECT_NEAR(up->normal.z, -1, 1e-12);
}

TEST(Scene, MovingAMeshMovesItsHitsWithoutRebuilding) {
  auto mesh = grid_mesh(8, 1);
  Scene scene;
  const int m = scene.add_mesh(mesh);
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> u(-0.9, 0.9);
  const AffineTransform t = AffineTransform::translation({0.2, -0.1, 0.3}) *
                            AffineTransform::rotation({0, 1, 0}, 20) *
                            AffineTransform::scaling(1.5);
  scene.set_transform(m, t);
  for (int i = 0; i < 200; ++i) {
    // A ray at a known local point, moved into the world.
    const Vec3d local{u(rng), u(rng), 0};
    const Vec3d target = t.apply_point(local);
    const Vec3d origin = target + Vec3d{0.1, 0.2, 3};
    const RayD ray{origin, normalize(target - origin)};
    auto hit = scene.intersect(ray);
    ASSERT_TRUE(hit) << i;
    EXPECT_NEAR(length(hit->point - target), 0, 2e-5) << i;
    EXPECT_NEAR(length(ray.at(hit->t) - target), 0, 2e-5) << i;
    auto again = scene.reattach(*hit);
    ASSERT_TRUE(again);
    EXPECT_EQ(again->point, hit->point);
  }
  EXPECT_THROW(scene.set_transform(m, AffineTransform::scaling(0)), std::invalid_argument);
  EXPECT_EQ(scene.transform(m), t);  // unchanged by the failed call
}

TEST(Scene, ARecentredScanFarFromTheWorldOriginIsHitExactly) {
  // A tilted 20 x 20 grid at UTM-like coordinates, given in double world coordinates.
  const Vec3d offset{512345.678, 4012345.321, 123.456};
  const auto grid = grid_mesh(20, 10);
  std::vector<Vec3d> world(grid->positions.size());
  for (std::size_t i = 0; i < world.size(); ++i) {
    const Vec3d p(grid->positions[i]);
    world[i] = offset + Vec3d{p.x, p.y, 0.3 * p.x + 0.1 * p.y};
  }
  auto mesh = std::make_shared<TriangleMesh>();
  mesh->triangles = grid->triangles;
  set_world_positions(*mesh, world);
  ASSERT_GT(length(mesh->origin), 1e6);  // recentred
  Scene scene;
  scene.add_mesh(mesh);
  EXPECT_EQ(scene.placement(0), AffineTransform::translation(mesh->origin));
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-9.5, 9.5);
  for (int i = 0; i < 500; ++i) {
    // The exact point on the plane z = 0.3 x + 0.1 y (relative to the offset).
    const double x = u(rng), y = u(rng);
    const Vec3d target = offset + Vec3d{x, y, 0.3 * x + 0.1 * y};
    const Vec3d eye = target + Vec3d{2.5, -1.5, 30};
    const auto hit = scene.intersect({eye, target - eye});
    ASSERT_TRUE(hit) << i;
    // Floats in world coordinates would be a quarter unit off here; floats relative to the
    // origin keep the grid's own precision.
    EXPECT_LT(length(hit->point - target), 1e-5) << i;
    EXPECT_NEAR(hit->t, 1.0, 1e-6) << i;
    const auto again = scene.reattach(*hit);
    ASSERT_TRUE(again);
    EXPECT_EQ(again->point, hit->point);
  }
  // Moving the scan composes with its origin: a translation back to the world origin.
  scene.set_transform(0, AffineTransform::translation(-offset));
  const auto hit = scene.intersect({{1, 2, 50}, {0, 0, -1}});
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->point.z, 0.3 * 1 + 0.1 * 2, 1e-5);
}

}  // namespace
}  // namespace sketch
