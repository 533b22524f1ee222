// SPDX-License-Identifier: BSD-3-Clause
#include "sketch/mesh/mesh.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

namespace sketch {
namespace {

TEST(Mesh, PolygonsAreFanTriangulatedInOrder) {
  TriangleMesh m;
  const std::uint32_t quad[] = {4, 5, 6, 7};
  const std::uint32_t pent[] = {0, 1, 2, 3, 8};
  m.add_polygon(quad, 4);
  m.add_polygon(pent, 5);
  ASSERT_EQ(m.triangle_count(), 5u);
  EXPECT_EQ(m.triangles[0], (std::array<std::uint32_t, 3>{4, 5, 6}));
  EXPECT_EQ(m.triangles[1], (std::array<std::uint32_t, 3>{4, 6, 7}));
  EXPECT_EQ(m.triangles[2], (std::array<std::uint32_t, 3>{0, 1, 2}));
  EXPECT_EQ(m.triangles[4], (std::array<std::uint32_t, 3>{0, 3, 8}));
}

TEST(Mesh, ValidationCountsWhatTheBvhSkips) {
  TriangleMesh m;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {nan, 0, 0}, {2, 0, 0}, {9, 9, 9}};
  m.triangles = {{0, 1, 2}, {0, 1, 3}, {0, 1, 4}, {0, 0, 2}};
  const MeshReport r = validate_mesh(m);
  EXPECT_EQ(r.non_finite_vertices, 1u);
  EXPECT_EQ(r.unusable_triangles, 1u);
  EXPECT_EQ(r.degenerate_triangles, 2u);  // collinear 0-1-4, repeated 0-0-2
  EXPECT_EQ(r.unused_vertices, 1u);
  EXPECT_NE(r.warning().find("1 vertices with NaN"), std::string::npos);
  EXPECT_TRUE(triangle_usable(m, 0));
  EXPECT_FALSE(triangle_usable(m, 1));
  EXPECT_FALSE(triangle_usable(m, 2));
  EXPECT_FALSE(triangle_usable(m, 3));
  EXPECT_EQ(m.bounds().upper, (Vec3f{9, 9, 9}));  // the NaN vertex does not poison bounds
}

TEST(Mesh, OutOfRangeIndexIsAnError) {
  TriangleMesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  m.triangles = {{0, 1, 3}};
  try {
    validate_mesh(m);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("triangle 0 uses vertex 3"), std::string::npos);
  }
}

TEST(Mesh, CleanMeshHasNoWarning) {
  TriangleMesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  m.triangles = {{0, 1, 2}};
  EXPECT_EQ(validate_mesh(m).warning(), "");
}

WorldBounds box(const Vec3d& lower, const Vec3d& upper) {
  WorldBounds b;
  b.grow(lower);
  b.grow(upper);
  return b;
}

TEST(MeshOrigin, MeshesNearTheWorldOriginKeepOriginZero) {
  EXPECT_EQ(choose_origin(box({-1, -1, -1}, {1, 1, 1})), (Vec3d{0, 0, 0}));
  // The centre is no farther from the world origin than the box is large.
  EXPECT_EQ(choose_origin(box({0, 0, 0}, {10, 10, 10})), (Vec3d{0, 0, 0}));
  EXPECT_EQ(choose_origin(box({-0.1, 0.05, -0.05}, {0.1, 0.2, 0.05})), (Vec3d{0, 0, 0}));
}

TEST(MeshOrigin, FarMeshesGetTheirCentreRoundedBelowTheirSize) {
  // 150 units across: rounded to hundreds.
  EXPECT_EQ(choose_origin(box({500048, 4000381, 55}, {500198, 4000531, 205})),
            (Vec3d{500100, 4000500, 100}));
  // 3 units across: rounded to units; a tiny box far away: to units as well.
  EXPECT_EQ(choose_origin(box({1000.2, -0.5, -0.5}, {1003.2, 0.5, 0.5})), (Vec3d{1002, 0, 0}));
  EXPECT_EQ(choose_origin(box({7e6 + 0.3, 0, 0}, {7e6 + 0.31, 0.01, 0.01})), (Vec3d{7e6, 0, 0}));
}

TEST(MeshOrigin, WorldPositionsKeepTheirDoubles) {
  const std::vector<Vec3d> world = {{500000.123456789, 4000000.987654321, 100.5},
                                    {500010.5, 4000000.25, 101.125},
                                    {500000.0, 4000012.75, 99.0625}};
  TriangleMesh m;
  set_world_positions(m, world);
  EXPECT_EQ(m.origin, (Vec3d{500010, 4000010, 100}));  // 12.75 across: rounded to tens
  // Within half a float step at the mesh's own size (12.75 units: 5e-7), not at 4e6.
  for (std::size_t i = 0; i < world.size(); ++i)
    EXPECT_LT(length(m.world_position(i) - world[i]), 1e-6) << i;
  // What a float in world coordinates would have kept: a quarter unit at 4e6.
  EXPECT_GT(std::abs(double(float(world[0].y)) - world[0].y), 0.01);
  const WorldBounds b = m.world_bounds();
  EXPECT_NEAR(b.lower.x, 500000, 1e-9);
  EXPECT_NEAR(b.upper.y, 4000012.75, 1e-9);
}

TEST(MeshOrigin, NonFiniteVerticesStayNonFiniteAndHugeOnesAreRefused) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  TriangleMesh m;
  set_world_positions(m, std::vector<Vec3d>{{1e6, 0, 0}, {nan, 0, 0}, {1e6 + 2, 0.25, 0}});
  EXPECT_EQ(m.origin, (Vec3d{1e6 + 1, 0, 0}));
  EXPECT_FALSE(is_finite(m.positions[1]));
  EXPECT_EQ(m.positions[2], (Vec3f{1, 0.25f, 0}));
  try {
    set_world_positions(m, std::vector<Vec3d>{{0, 0, 0}, {0, 2e38, 0}});
    FAIL() << "a vertex at 2e38 was accepted";
  } catch (const std::range_error& e) {
    EXPECT_NE(std::string(e.what()).find("vertex 1"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace sketch
