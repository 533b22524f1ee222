// SPDX-License-Identifier: BSD-3-Clause
// cut_region on grids: areas to 1e-9, complements to 1e-12, valid cut meshes; seeds.
#include "region_test_support.h"

namespace sketch {
namespace {

using namespace region_testing;

TEST(RegionGrid, NonConvexPolygonHasItsArea) {
  const int n = 32;  // a power of two: the grid's float vertices are exact
  auto scene = scene_of(testing::grid(n));
  const SurfacePath path = polygon_path(scene->mesh(0), n, kArrow);
  ASSERT_GT(path.points.size(), 100u);
  const Region r = cut_region(*scene, path);
  const double expected = polygon_area(kArrow);
  EXPECT_NEAR(r.area, expected, 1e-9 * expected);
  EXPECT_NEAR(r.area + r.complement_area, 1.0, 1e-12);
  double perimeter = 0;
  for (std::size_t i = 0; i < kArrow.size(); ++i) {
    const Vec2 &a = kArrow[i], &b = kArrow[(i + 1) % kArrow.size()];
    perimeter += std::hypot(b[0] - a[0], b[1] - a[1]);
  }
  EXPECT_NEAR(r.perimeter, perimeter, 1e-12);
  EXPECT_FALSE(r.split_triangles.empty());
  EXPECT_FALSE(r.inside_triangles.empty());
  EXPECT_TRUE(std::is_sorted(r.inside_triangles.begin(), r.inside_triangles.end()));
  expect_valid_cut(*scene, r);
  // The same curve walked the other way round, and without the cut mesh.
  SurfacePath reversed = path;
  std::reverse(reversed.points.begin(), reversed.points.end());
  const Region back = cut_region(*scene, reversed, {}, RegionDetail::area_only);
  EXPECT_NEAR(back.area, r.area, 1e-14);
  EXPECT_TRUE(back.cut.triangles.empty());
  EXPECT_EQ(back.inside_triangles, r.inside_triangles);
  EXPECT_EQ(back.split_triangles, r.split_triangles);
}

TEST(RegionGrid, EdgePointsWithinTheContractsTolerance) {
  // Points on edges whose zero barycentric is off by up to 1e-12, as a walk may leave them.
  const int n = 32;
  auto scene = scene_of(testing::grid(n));
  SurfacePath path = polygon_path(scene->mesh(0), n, kArrow);
  int k = 0;
  for (SurfaceHit& p : path.points) {
    const double noise = (++k % 2 ? 1 : -1) * 7e-13;
    if (p.b1 == 0) p.b1 = noise;
    if (p.b2 == 0) p.b2 = noise;
    if (p.b1 + p.b2 == 1) p.b1 -= noise;
  }
  const Region r = cut_region(*scene, path);
  EXPECT_NEAR(r.area, polygon_area(kArrow), 1e-9 * polygon_area(kArrow));
  expect_valid_cut(*scene, r);
}

TEST(RegionGrid, ZigzagAcrossOneEdge) {
  // A comb crossing the vertical edge x = 1/2 (edge 1 of the lower-right triangle of cell
  // (0, 0): rounded coordinates) eight times: its pieces have runs of points on that edge.
  auto scene = scene_of(testing::grid(2));
  std::vector<Vec2> comb{{0.45, 0.02}, {0.47, 0.02}};
  for (int k = 0; k < 4; ++k) {
    const double y = 0.05 + 0.1 * k;
    comb.push_back({0.47, y});
    comb.push_back({0.57, y});
    comb.push_back({0.57, y + 0.05});
    comb.push_back({0.47, y + 0.05});
  }
  comb.push_back({0.45, 0.45});
  const SurfacePath path = polygon_path(scene->mesh(0), 2, comb);
  const Region r = cut_region(*scene, path);
  EXPECT_NEAR(r.area, polygon_area(comb), 1e-14);
  EXPECT_NEAR(r.area + r.complement_area, 1.0, 1e-14);
  expect_valid_cut(*scene, r);
}

TEST(RegionGrid, PolygonThroughGridVerticesAndAlongEdges) {
  const int n = 32;
  auto scene = scene_of(testing::grid(n));
  const double h = 1.0 / n;
  // Along the grid lines y = 4h and x = 20h, down a cell diagonal, then a slope-2 edge through
  // the vertices (6h, 8h), (8h, 12h), ..., an apex touching the line y = 26h at one point,
  // and a free edge back.
  const std::vector<Vec2> polygon{{4 * h, 4 * h},      {20 * h, 4 * h},  {20 * h, 14 * h},
                                  {16 * h, 10 * h},    {14 * h, 20 * h}, {11.3 * h, 26 * h},
                                  {8.7 * h, 21.1 * h}, {4 * h, 12 * h}};
  const SurfacePath path = polygon_path(scene->mesh(0), n, polygon);
  const Region r = cut_region(*scene, path);
  const double expected = polygon_area(polygon);
  EXPECT_NEAR(r.area, expected, 1e-9 * expected);
  EXPECT_NEAR(r.area + r.complement_area, 1.0, 1e-12);
  expect_valid_cut(*scene, r);
}

TEST(RegionGrid, SquareAlongGridLinesKeepsWholeTriangles) {
  const int n = 16;
  auto scene = scene_of(testing::grid(n));
  const double h = 1.0 / n;
  const std::vector<Vec2> square{{3 * h, 3 * h}, {9 * h, 3 * h}, {9 * h, 7 * h}, {3 * h, 7 * h}};
  const Region r = cut_region(*scene, polygon_path(scene->mesh(0), n, square));
  EXPECT_NEAR(r.area, 24 * h * h, 1e-14);
  EXPECT_EQ(r.inside_triangles.size(), 48u);
  EXPECT_TRUE(r.split_triangles.empty());
  EXPECT_EQ(r.cut.triangles.size(), scene->mesh(0).triangle_count());
  expect_valid_cut(*scene, r);
}

TEST(RegionGrid, CurveInsideOneTriangle) {
  // A coarse grid: the whole curve lies inside one triangle, whose rest has a hole.
  auto scene = scene_of(testing::grid(2));
  const std::vector<Vec2> small{{0.30, 0.05}, {0.45, 0.12}, {0.40, 0.20}, {0.34, 0.11}};
  const SurfacePath path = polygon_path(scene->mesh(0), 2, small);
  ASSERT_EQ(path.points.size(), small.size());
  const Region r = cut_region(*scene, path);
  EXPECT_NEAR(r.area, polygon_area(small), 1e-15);
  EXPECT_NEAR(r.area + r.complement_area, 1.0, 1e-14);
  EXPECT_EQ(r.split_triangles.size(), 1u);
  expect_valid_cut(*scene, r);
  // The larger side by a seed outside the curve but in the same triangle.
  RegionSide side;
  side.seed = bind(scene->mesh(0), 0.42, 0.05, {0.42, 0.05});
  const Region big = cut_region(*scene, path, side);
  EXPECT_NEAR(big.area, 1.0 - polygon_area(small), 1e-14);
  expect_valid_cut(*scene, big);
}

TEST(RegionGrid, MovedMeshMeasuresInWorldUnits) {
  const int n = 32;
  const AffineTransform place = AffineTransform::translation({1000, -20, 7}) *
                                AffineTransform::rotation({1, 2, 3}, 40) *
                                AffineTransform::scaling(2.5);
  auto scene = scene_of(testing::grid(n), place);
  const Region r = cut_region(*scene, polygon_path(scene->mesh(0), n, kArrow));
  const double expected = polygon_area(kArrow) * 2.5 * 2.5;
  EXPECT_NEAR(r.area, expected, 1e-9 * expected);
  EXPECT_NEAR(r.area + r.complement_area, mesh_area(*scene, 0), 1e-12 * 6.25);
  expect_valid_cut(*scene, r);
}

TEST(RegionSeed, SeedPicksItsSide) {
  const int n = 32;
  auto scene = scene_of(testing::grid(n));
  const SurfacePath path = polygon_path(scene->mesh(0), n, kArrow);
  const double polygon = polygon_area(kArrow);
  ASSERT_LT(polygon, 0.5);  // unseeded, the polygon is the smaller side
  RegionSide outside;
  outside.seed = bind(scene->mesh(0), 0.95, 0.05, {0.95, 0.05});
  const Region out = cut_region(*scene, path, outside);
  EXPECT_NEAR(out.area, 1 - polygon, 1e-9);
  EXPECT_NEAR(out.complement_area, polygon, 1e-9);
  expect_valid_cut(*scene, out);
  RegionSide in;
  in.seed = bind(scene->mesh(0), 0.5, 0.4, {0.5, 0.4});
  EXPECT_NEAR(cut_region(*scene, path, in).area, polygon, 1e-9);
  // A seed in a triangle the curve splits, on each side of it.
  RegionSide near_in, near_out;
  near_in.seed = bind(scene->mesh(0), 0.213 + 0.002, 0.171 + 0.0015, {0.215, 0.1725});
  near_out.seed = bind(scene->mesh(0), 0.213 - 0.002, 0.171, {0.211, 0.171});
  EXPECT_NEAR(cut_region(*scene, path, near_in).area, polygon, 1e-9);
  EXPECT_NEAR(cut_region(*scene, path, near_out).area, 1 - polygon, 1e-9);
  // A seed on another mesh.
  RegionSide elsewhere;
  elsewhere.seed = outside.seed;
  elsewhere.seed->surface = 3;
  EXPECT_NE(error_of(*scene, path, elsewhere).find("seed"), std::string::npos);
}

}  // namespace
}  // namespace sketch
