// SPDX-License-Identifier: GPL-3.0-or-later
// Exact paths solved on ellipsoid windows (windowed_shortest_path): the same answer as the
// whole mesh gives, never longer than the edge-graph path, on a small part of a big mesh.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "geodesic/windowed_path.h"
#include "geodesic_test_meshes.h"

namespace sketch::geodesic {
namespace {

using namespace sketch::geodesic::testing;

Vec3d on_sphere(double theta, double phi) {
  return {std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta)};
}

TEST(WindowedGeodesic, EqualsTheWholeMeshSolve) {
  for (const TriangleMesh& m : {grid_cube(4), octa_sphere(24)}) {
    const Fixture f(m);
    const GeodesicMesh whole(*f.mesh);
    const EdgeGraph graph(*f.mesh);
    const MeshAdjacency adjacency(*f.mesh);
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-1.5, 1.5);
    for (int i = 0; i < 12; ++i) {
      const Vec3d c{0.5, 0.5, 0.5};
      const MeshPoint a = f.at(c + Vec3d{u(rng), u(rng), u(rng)});
      const MeshPoint b = f.at(c + Vec3d{u(rng), u(rng), u(rng)});
      const MeshPoint stops[] = {a, b};
      std::vector<LegReport> legs;
      const GeodesicPath windowed = windowed_shortest_path(graph, adjacency, stops, {}, &legs);
      const GeodesicPath reference = shortest_path(whole, a, b);
      EXPECT_NEAR(windowed.length, reference.length, 1e-9 * reference.length) << "pair " << i;
      expect_bound(*f.mesh, windowed);
      ASSERT_EQ(legs.size(), 1u);
      EXPECT_LE(legs[0].length, legs[0].bound);
      EXPECT_LE(windowed.length, legs[0].edge_length * (1 + 1e-12));      // never above Dijkstra's
      EXPECT_LE(windowed.length, legs[0].shortened_length * (1 + 1e-9));  // CGAL rounds
      EXPECT_EQ(windowed.path.points.front().triangle, a.triangle);
      EXPECT_EQ(windowed.path.points.back().triangle, b.triangle);
    }
  }
}

TEST(WindowedGeodesic, ABigSphereSolvesOnASmallWindow) {
  const Fixture f(octa_sphere(120));
  ASSERT_GE(f.mesh->triangle_count(), 100000u);
  const EdgeGraph graph(*f.mesh);
  const MeshAdjacency adjacency(*f.mesh);
  Vec3d pa, pb;
  const MeshPoint stops[] = {f.at(on_sphere(1.0, 0.3), &pa), f.at(on_sphere(1.25, 0.45), &pb)};
  std::vector<LegReport> legs;
  const GeodesicPath path = windowed_shortest_path(graph, adjacency, stops, {}, &legs);
  const double arc = std::acos(dot(normalize(pa), normalize(pb)));
  EXPECT_NEAR(path.length, arc, 0.002 * arc);
  EXPECT_GE(path.length, length(pb - pa));
  expect_bound(*f.mesh, path);
  ASSERT_EQ(legs.size(), 1u);
  EXPECT_EQ(legs[0].windows, 1);
  EXPECT_LT(legs[0].window_triangles, f.mesh->triangle_count() / 50);
  EXPECT_GT(legs[0].edge_length, path.length);  // the edge graph zig-zags
  EXPECT_LT(legs[0].shortened_length, legs[0].edge_length);
  EXPECT_GE(legs[0].shortened_length, path.length * (1 - 1e-12));
}

TEST(WindowedGeodesic, ViaPointsAndPlacement) {
  const Fixture f(grid_cube(4));
  const EdgeGraph graph(*f.mesh);
  const MeshAdjacency adjacency(*f.mesh);
  const MeshPoint a = f.at({0.3, 0.1, 0}), v = f.at({0.5, 0, 0.5}), b = f.at({0.7, 0.2, 1});
  const MeshPoint stops[] = {a, v, b};
  const PathFrame frame{AffineTransform::translation({1000, -20, 3}) * AffineTransform::scaling(2),
                        1};
  std::vector<LegReport> legs;
  const GeodesicPath path = windowed_shortest_path(graph, adjacency, stops, frame, &legs);
  EXPECT_EQ(legs.size(), 2u);
  EXPECT_NEAR(path.length, 2 * (std::hypot(0.2, 0.6) + std::hypot(0.2, 0.7)), 1e-9);
  EXPECT_EQ(path.path.points.front().surface, 1);
  EXPECT_LE(length(path.path.points.front().point -
                   frame.placement.apply_point(local_position(*f.mesh, a))),
            1e-9);
  // The same points as the whole mesh's solve, the via point among them on its own triangle.
  const GeodesicMesh whole(*f.mesh);
  const GeodesicPath reference = shortest_path(whole, stops, frame);
  ASSERT_EQ(path.path.points.size(), reference.path.points.size());
  for (std::size_t i = 0; i < path.path.points.size(); ++i)
    EXPECT_LE(length(path.path.points[i].point - reference.path.points[i].point), 1e-9);
  bool via_on_its_triangle = false;
  for (const SurfaceHit& h : path.path.points)
    via_on_its_triangle |=
        h.triangle == v.triangle &&
        length(h.point - frame.placement.apply_point(local_position(*f.mesh, v))) < 1e-9;
  EXPECT_TRUE(via_on_its_triangle);
}

TEST(MovingStop, EveryPositionGivesTheWindowedPath) {
  const Fixture f(octa_sphere(40));
  const EdgeGraph graph(*f.mesh);
  const MeshAdjacency adjacency(*f.mesh);
  const MeshPoint a = f.at(on_sphere(1.0, 0.2)), c = f.at(on_sphere(1.0, 1.4));
  const MeshPoint b = f.at(on_sphere(0.8, 0.8));
  MovingStop drag(graph, adjacency, {a, b, c}, 1);
  EXPECT_EQ(drag.trees_built(), 0);
  // Small moves of the middle point: the trees built at the first position serve them all.
  for (int i = 0; i <= 10; ++i) {
    const MeshPoint x = f.at(on_sphere(0.8 + 0.01 * i, 0.8 + 0.015 * i));
    const GeodesicPath moved = drag.path_with(x);
    const MeshPoint stops[] = {a, x, c};
    const GeodesicPath reference = windowed_shortest_path(graph, adjacency, stops);
    EXPECT_NEAR(moved.length, reference.length, 1e-9 * reference.length) << "position " << i;
    expect_bound(*f.mesh, moved);
  }
  EXPECT_EQ(drag.trees_built(), 2);
  // A move far out of the windows: the trees are built again there, and the path is still the
  // shortest.
  const MeshPoint far = f.at(on_sphere(2.2, 3.0));
  const GeodesicPath moved = drag.path_with(far);
  const MeshPoint stops[] = {a, far, c};
  EXPECT_NEAR(moved.length, windowed_shortest_path(graph, adjacency, stops).length,
              1e-9 * moved.length);
  EXPECT_GT(drag.trees_built(), 2);
  // Without building: nothing until prepare() has built the trees, then the same paths, and
  // nothing again for a point the trees do not hold.
  MovingStop kept(graph, adjacency, {a, b, c}, 1);
  EXPECT_FALSE(kept.path_from_trees(b));
  kept.prepare(b);
  EXPECT_EQ(kept.trees_built(), 2);
  const auto near = kept.path_from_trees(f.at(on_sphere(0.85, 0.85)));
  ASSERT_TRUE(near);
  const MeshPoint near_stops[] = {a, f.at(on_sphere(0.85, 0.85)), c};
  EXPECT_NEAR(near->length, windowed_shortest_path(graph, adjacency, near_stops).length,
              1e-9 * near->length);
  EXPECT_FALSE(kept.path_from_trees(far));
  EXPECT_EQ(kept.trees_built(), 2);
  // The end stop moving: one tree, from its one neighbour.
  MovingStop end(graph, adjacency, {a, b, c}, 2);
  const MeshPoint y = f.at(on_sphere(1.1, 1.5));
  const MeshPoint end_stops[] = {a, b, y};
  EXPECT_NEAR(end.path_with(y).length, windowed_shortest_path(graph, adjacency, end_stops).length,
              1e-9);
  EXPECT_EQ(end.trees_built(), 1);
}

/// The plane z = 0 over [-10, 10] x [-10, 15] in unit squares, with a slit x in [0, 1] from
/// y = -6 to y = 12 cut out: the way round its lower end is much shorter than round its top.
TriangleMesh slit_plane() {
  TriangleMesh m;
  std::vector<Vec3d> points;
  for (int y = -10; y <= 15; ++y)
    for (int x = -10; x <= 10; ++x)
      points.push_back({double(x), double(y), 0});
  set_world_positions(m, points);
  const auto v = [](int x, int y) { return static_cast<std::uint32_t>((y + 10) * 21 + (x + 10)); };
  for (int y = -10; y < 15; ++y)
    for (int x = -10; x < 10; ++x) {
      if (x == 0 && y >= -6 && y < 12) continue;  // the slit
      m.triangles.push_back({v(x, y), v(x + 1, y), v(x + 1, y + 1)});
      m.triangles.push_back({v(x, y), v(x + 1, y + 1), v(x, y + 1)});
    }
  return m;
}

TEST(MovingStop, APathTheTreeHoldsIsRejectedWhenAShorterOneMayLeaveTheWindow) {
  // The tree from a is built for b0 far up a's side of the slit: its window (|p - a| +
  // |p - b0| <= 18) reaches round the slit's top but not its lower end. x across the slit is
  // inside the window, and the tree has a path to it, round the top (25.1); but
  // d + |x - b0| = 34.6 > 18, so a shorter path may leave the window (round the lower end,
  // 13.2): the tree must not give it.
  const Fixture f(slit_plane());
  const EdgeGraph graph(*f.mesh);
  const MeshAdjacency adjacency(*f.mesh);
  const MeshPoint a = f.at({-1, 0.2, 0}), b0 = f.at({-1, 9, 0}), x = f.at({2, 0.2, 0});
  MovingStop drag(graph, adjacency, {a, b0}, 1);
  drag.prepare(b0);
  EXPECT_EQ(drag.trees_built(), 1);
  EXPECT_FALSE(drag.path_from_trees(x));
  EXPECT_EQ(drag.trees_built(), 1);
  const GeodesicPath moved = drag.path_with(x);  // built again around x
  EXPECT_EQ(drag.trees_built(), 2);
  const MeshPoint stops[] = {a, x};
  const double shortest = windowed_shortest_path(graph, adjacency, stops).length;
  EXPECT_NEAR(moved.length, shortest, 1e-9 * shortest);
  EXPECT_NEAR(shortest, 2 * std::hypot(1.0, 6.2) + 1, 1e-9);  // round the lower end
  expect_bound(*f.mesh, moved);
  // Near b0 the same tree serves: a move up a's side needs no new tree.
  MovingStop near(graph, adjacency, {a, b0}, 1);
  near.prepare(b0);
  const auto up = near.path_from_trees(f.at({-1.5, 8, 0}));
  ASSERT_TRUE(up);
  EXPECT_NEAR(up->length, std::hypot(0.5, 7.8), 1e-9);
}

TEST(WindowedGeodesic, PartsApartAndBadPointsAreErrors) {
  TriangleMesh two = two_cubes_apart();
  const Fixture f(std::move(two));
  const EdgeGraph graph(*f.mesh);
  const MeshAdjacency adjacency(*f.mesh);
  const MeshPoint apart[] = {f.at({0.5, 0.5, 0}), f.at({3.5, 0.5, 1})};
  EXPECT_THROW(windowed_shortest_path(graph, adjacency, apart), GeodesicError);
  const MeshPoint degenerate[] = {
      MeshPoint{static_cast<std::int64_t>(f.mesh->triangle_count() - 1), 0.2, 0.2},
      f.at({0.5, 0.5, 1})};
  EXPECT_THROW(windowed_shortest_path(graph, adjacency, degenerate), GeodesicError);
  const MeshPoint one[] = {f.at({0.5, 0.5, 1})};
  EXPECT_THROW(windowed_shortest_path(graph, adjacency, one), GeodesicError);
  const MeshPoint across[] = {f.at({0.5, 0.5, 0}), f.at({0.5, 0.5, 1})};
  EXPECT_NEAR(windowed_shortest_path(graph, adjacency, across).length, 2.0, 1e-9);
}

}  // namespace
}  // namespace sketch::geodesic
