// SPDX-License-Identifier: BSD-3-Clause
#include "sketch/bvh/bvh.h"

#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "sketch/bvh/bvh_builder.h"
#include "sketch/bvh/mesh_bvh.h"
#include "test_meshes.h"

namespace sketch {
namespace {

using testing::triangle_soup;
using testing::uv_sphere;

Ray random_ray(std::mt19937& rng) {
  std::uniform_real_distribution<float> u(-1, 1);
  const Vec3f origin = Vec3f{u(rng), u(rng), u(rng)} * 2.0f + Vec3f{0.5f, 0.5f, 0.5f};
  const Vec3f target{(u(rng) + 1) / 2, (u(rng) + 1) / 2, (u(rng) + 1) / 2};
  return {origin, target - origin};
}

class BuilderTest : public ::testing::TestWithParam<BvhBuilder> {};

TEST_P(BuilderTest, ClosestHitEqualsBruteForce) {
  const TriangleMesh mesh = triangle_soup(3000, 1);
  MeshBvh::Options options;
  options.builder = GetParam();
  const MeshBvh bvh(mesh, options);
  std::mt19937 rng(2);
  int hits = 0;
  for (int i = 0; i < 3000; ++i) {
    const Ray ray = random_ray(rng);
    const auto expected = closest_hit_brute_force(mesh, ray);
    const auto got = bvh.closest_hit(ray);
    ASSERT_EQ(expected.has_value(), got.has_value()) << "ray " << i;
    if (!got) continue;
    ++hits;
    EXPECT_EQ(got->t, expected->t);
    EXPECT_EQ(got->triangle, expected->triangle);
    EXPECT_EQ(bvh.any_hit(ray), true);
    Ray shorter = ray;
    shorter.t_max = got->t * 0.999f;
    EXPECT_FALSE(bvh.closest_hit(shorter).has_value());
  }
  EXPECT_GT(hits, 1000);
}

TEST_P(BuilderTest, TreeIsWellFormed) {
  const TriangleMesh mesh = triangle_soup(5000, 3);
  MeshBvh::Options options;
  options.builder = GetParam();
  const MeshBvh mb(mesh, options);
  const Bvh& bvh = mb.bvh();
  std::vector<int> seen(mesh.triangle_count(), 0);
  std::size_t leaves = 0;
  for (const BvhNode& n : bvh.nodes) {
    if (n.is_leaf()) {
      ++leaves;
      EXPECT_LE(n.count, 8u);
      for (std::uint32_t i = n.first; i < n.first + n.count; ++i) {
        const std::uint32_t k = bvh.primitive_indices[i];
        ++seen[k];
        const BBox tb = mesh.triangle_bounds(k);
        for (int a = 0; a < 3; ++a) {
          EXPECT_LE(n.box.lower[a], tb.lower[a]);
          EXPECT_GE(n.box.upper[a], tb.upper[a]);
        }
      }
    } else {
      for (std::uint32_t c = n.first; c < n.first + 2; ++c)
        for (int a = 0; a < 3; ++a) {
          EXPECT_LE(n.box.lower[a], bvh.nodes[c].box.lower[a]);
          EXPECT_GE(n.box.upper[a], bvh.nodes[c].box.upper[a]);
        }
    }
  }
  for (int s : seen)
    ASSERT_EQ(s, 1);
  const BvhStats stats = mb.stats();
  EXPECT_EQ(stats.leaves, leaves);
  EXPECT_EQ(stats.nodes, bvh.nodes.size());
  EXPECT_EQ(stats.nodes, 2 * leaves - 1);
  EXPECT_GT(stats.depth, 5u);
  EXPECT_EQ(stats.bytes, bvh.nodes.size() * 32 + bvh.primitive_indices.size() * 4);
}

INSTANTIATE_TEST_SUITE_P(Builders, BuilderTest,
                         ::testing::Values(BvhBuilder::sah, BvhBuilder::median));

TEST(Bvh, SahCostIsBelowMedianCost) {
  const TriangleMesh mesh = uv_sphere(120, 240);
  MeshBvh::Options sah, median;
  median.builder = BvhBuilder::median;
  const BvhStats s = MeshBvh(mesh, sah).stats();
  // Compare both trees under the same cost constants.
  const BvhStats m =
      MeshBvh(mesh, median).bvh().stats(sah.sah.traversal_cost, sah.sah.intersection_cost);
  EXPECT_LT(s.sah_cost, m.sah_cost);
}

TEST(Bvh, ConfigIsHonoured) {
  const TriangleMesh mesh = triangle_soup(4000, 9);
  MeshBvh::Options options;
  options.sah.max_leaf_size = 2;
  options.sah.intersection_cost = 100;  // leaves are expensive: split as far as allowed
  const BvhStats s = MeshBvh(mesh, options).stats();
  EXPECT_LE(s.max_leaf_size, 2u);
  options.sah.max_leaf_size = 16;
  options.sah.intersection_cost = 0.01f;  // leaves are cheap: few splits
  const BvhStats big = MeshBvh(mesh, options).stats();
  EXPECT_GT(big.max_leaf_size, 8u);
  EXPECT_LT(big.nodes, s.nodes);
}

TEST(Bvh, IdenticalTrianglesStayWithinTheDepthLimit) {
  // Every centroid coincides: no split plane exists; the builder must still terminate with
  // leaves no larger than the maximum and a depth the traversal stack can hold.
  TriangleMesh mesh;
  mesh.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  for (int i = 0; i < 10000; ++i)
    mesh.triangles.push_back({0, 1, 2});
  const MeshBvh bvh(mesh);
  const BvhStats s = bvh.stats();
  EXPECT_LE(s.max_leaf_size, 8u);
  EXPECT_LE(s.depth, 64u);
  const auto hit = bvh.closest_hit({{0.2f, 0.2f, 1}, {0, 0, -1}});
  ASSERT_TRUE(hit);
  EXPECT_FLOAT_EQ(hit->t, 1);
}

TEST(Bvh, EmptyAndDegenerateMeshesNeverHit) {
  const TriangleMesh empty;
  const Ray ray{{0, 0, 1}, {0, 0, -1}};
  EXPECT_FALSE(MeshBvh(empty).closest_hit(ray));
  EXPECT_FALSE(MeshBvh(empty).any_hit(ray));
  TriangleMesh flat;
  flat.positions = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {0, 1, 0}};
  flat.triangles = {{0, 1, 2}, {0, 0, 3}};
  const MeshBvh bvh(flat);
  EXPECT_TRUE(bvh.bvh().empty());
  EXPECT_FALSE(bvh.closest_hit(ray));
}

TEST(Bvh, NonFiniteVerticesAreSkipped) {
  TriangleMesh mesh = testing::grid(4);
  mesh.positions[0].x = std::numeric_limits<float>::quiet_NaN();
  const MeshBvh bvh(mesh);
  // The grid still answers elsewhere.
  const auto hit = bvh.closest_hit({{0.6f, 0.6f, 1}, {0, 0, -1}});
  ASSERT_TRUE(hit);
  EXPECT_FLOAT_EQ(hit->t, 1);
  EXPECT_FALSE(bvh.closest_hit({{0.01f, 0.005f, 1}, {0, 0, -1}}));
}

// pbrt-v4's watertightness property: from inside a closed mesh every ray must hit.
TEST(Bvh, RaysFromInsideAClosedMeshAllHit) {
  const TriangleMesh sphere = uv_sphere(64, 128, 1.0f, {0.1f, -0.2f, 0.3f});
  const MeshBvh bvh(sphere);
  std::mt19937 rng(4);
  std::normal_distribution<float> n(0, 1);
  std::uniform_real_distribution<float> u(-0.5f, 0.5f);
  for (int i = 0; i < 100000; ++i) {
    const Ray ray{Vec3f{0.1f, -0.2f, 0.3f} + Vec3f{u(rng), u(rng), u(rng)},
                  {n(rng), n(rng), n(rng)}};
    ASSERT_TRUE(bvh.any_hit(ray)) << i;
    ASSERT_TRUE(bvh.closest_hit(ray)) << i;
  }
}

// Rays aimed at the grid's vertices and at points on its shared edges never fall through.
TEST(Bvh, GridEdgesAndVerticesNeverLeak) {
  const TriangleMesh g = testing::grid(32);
  const MeshBvh bvh(g);
  std::mt19937 rng(8);
  std::uniform_real_distribution<float> u(0, 1);
  for (int i = 0; i < 50000; ++i) {
    const auto& tri = g.triangles[rng() % g.triangles.size()];
    const int e = static_cast<int>(rng() % 3);
    const Vec3f a = g.positions[tri[e]], b = g.positions[tri[(e + 1) % 3]];
    const Vec3f target = (i % 4 == 0) ? a : a + (b - a) * u(rng);
    if (target.x <= 0 || target.y <= 0 || target.x >= 1 || target.y >= 1) continue;  // border
    const Vec3f origin{u(rng) * 3 - 1, u(rng) * 3 - 1, 0.5f + u(rng)};
    ASSERT_TRUE(bvh.closest_hit({origin, target - origin})) << i;
  }
}

}  // namespace
}  // namespace sketch
