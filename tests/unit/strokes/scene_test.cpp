// SPDX-License-Identifier: BSD-3-Clause
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <memory>
#include <random>
#include <vector>

#include "sketch/geometry/affine_transform.h"
#include "sketch/strokes/scene.h"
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

/// The world point at barycentrics (b1, b2) of triangle k of `mesh` under `t`, computed here:
/// the file's vertices (origin + positions, in double) moved by `t` one by one, then combined.
Vec3d moved_point(const TriangleMesh& mesh, const AffineTransform& t, std::int64_t k, double b1,
                  double b2, Vec3d* normal = nullptr) {
  const auto& tri = mesh.triangles.at(static_cast<std::size_t>(k));
  Vec3d w[3];
  for (int i = 0; i < 3; ++i)
    w[i] = t.apply_point(mesh.origin + Vec3d(mesh.positions[tri[i]]));
  if (normal) *normal = normalize(cross(w[1] - w[0], w[2] - w[0]));
  return w[0] * (1 - b1 - b2) + w[1] * b1 + w[2] * b2;
}

TEST(Scene, MovingAMeshMovesItsHitsWithoutRebuilding) {
  // A grid away from the world origin, so that it is stored relative to an origin of its own:
  // an attachment must follow the file's coordinates (origin + positions), not the floats.
  const auto grid = grid_mesh(8, 1);
  std::vector<Vec3d> world;
  for (const Vec3f& p : grid->positions)
    world.push_back(Vec3d(p) + Vec3d{40, -30, 20});
  auto mesh = std::make_shared<TriangleMesh>();
  mesh->triangles = grid->triangles;
  set_world_positions(*mesh, world);
  ASSERT_GT(length(mesh->origin), 10.0);
  Scene scene;
  const int m = scene.add_mesh(mesh);
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> u(-0.9, 0.9);
  const AffineTransform t = AffineTransform::translation({0.2, -0.1, 0.3}) *
                            AffineTransform::rotation({0, 1, 0}, 20) *
                            AffineTransform::scaling(1.5);
  // Where the mesh goes afterwards: another rotation, scale and translation, and a shear (so a
  // normal moved as a vector instead of by the inverse transpose would tilt).
  AffineTransform shear;
  shear.m[8] = 0.4;  // z += 0.4 x: tilts the grid's plane
  const AffineTransform moved = AffineTransform::translation({-3, 5, 1.5}) *
                                AffineTransform::rotation({1, 2, 0.5}, -50) * shear *
                                AffineTransform::scaling(0.7);
  struct Recorded {
    SurfaceHit hit;
    Vec3d file_point;  ///< the aimed point in the file's coordinates
  };
  std::vector<Recorded> recorded;
  scene.set_transform(m, t);
  for (int i = 0; i < 200; ++i) {
    // A ray at a known point of the file's grid, moved into the world.
    const Vec3d file_point = Vec3d{u(rng), u(rng), 0} + Vec3d{40, -30, 20};
    const Vec3d target = t.apply_point(file_point);
    const Vec3d origin = target + Vec3d{0.1, 0.2, 3};
    const RayD ray{origin, normalize(target - origin)};
    auto hit = scene.intersect(ray);
    ASSERT_TRUE(hit) << i;
    EXPECT_NEAR(length(hit->point - target), 0, 2e-5) << i;
    EXPECT_NEAR(length(ray.at(hit->t) - target), 0, 2e-5) << i;
    // The recorded triangle and barycentrics name that point.
    EXPECT_NEAR(length(moved_point(*mesh, t, hit->triangle, hit->b1, hit->b2) - target), 0, 2e-5)
        << i;
    recorded.push_back({*hit, file_point});
  }
  // Move the mesh after the hits were recorded: each attachment follows it, to the point the
  // test computes from the triangle's own vertices under the new transform.
  scene.set_transform(m, moved);
  for (std::size_t i = 0; i < recorded.size(); ++i) {
    const SurfaceHit& hit = recorded[i].hit;
    const auto again = scene.reattach(hit);
    ASSERT_TRUE(again) << i;
    Vec3d normal;
    const Vec3d expected = moved_point(*mesh, moved, hit.triangle, hit.b1, hit.b2, &normal);
    EXPECT_LT(length(again->point - expected), 1e-9) << i;
    EXPECT_GT(length(again->point - hit.point), 1.0) << i;  // it did move
    // The aimed point itself, moved: within the hit's precision of the aim.
    EXPECT_LT(length(again->point - moved.apply_point(recorded[i].file_point)), 2e-5) << i;
    EXPECT_NEAR(dot(again->normal, normal), 1, 1e-9) << i;  // det > 0: the same winding
    EXPECT_EQ(again->surface, m);
    EXPECT_EQ(again->triangle, hit.triangle);
    EXPECT_EQ(again->b1, hit.b1);
    EXPECT_EQ(again->b2, hit.b2);
  }
  // An attachment that names no triangle of the mesh is refused.
  SurfaceHit stale = recorded.front().hit;
  stale.triangle = static_cast<std::int64_t>(mesh->triangle_count());
  EXPECT_FALSE(scene.reattach(stale));
  EXPECT_THROW(scene.set_transform(m, AffineTransform::scaling(0)), std::invalid_argument);
  EXPECT_EQ(scene.transform(m), moved);  // unchanged by the failed call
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
