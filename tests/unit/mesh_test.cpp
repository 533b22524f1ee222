#include "sketch/mesh.h"

#include <gtest/gtest.h>

#include <limits>
#include <stdexcept>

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

}  // namespace
}  // namespace sketch
