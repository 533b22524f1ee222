// SPDX-License-Identifier: GPL-3.0-or-later
// Exact shortest paths (app/geodesic, CGAL): lengths against closed forms on a cube and a
// sphere, the binding of every path point, and `sketch3d-cli geodesic` as a user runs it.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <numbers>
#include <sstream>
#include <string>

#include "cli_runner.h"
#include "geodesic/geodesic_path.h"
#include "geodesic_test_meshes.h"
#include "sketch/strokes/scene.h"
#include "test_meshes.h"

namespace sketch::geodesic {
namespace {

using namespace sketch::geodesic::testing;

TEST(Geodesic, CubeOppositeFacesMatchTheUnfolding) {
  const Fixture f(grid_cube(4));
  const GeodesicMesh g(*f.mesh);
  EXPECT_EQ(g.report().faces_left_out(), 0u);
  // Bottom (z = 0) to top (z = 1), both near the face y = 0: unfolded over that face the path
  // is straight, from (0.3, -0.1) to (0.7, 1.2) in (x, distance up the side).
  struct Case {
    Vec3d from, to;
  };
  const Case cases[] = {{{0.3, 0.1, 0}, {0.7, 0.2, 1}},
                        {{0.15, 0.4, 0}, {0.2, 0.7, 1}},
                        {{0.6, 0.35, 0}, {0.4, 0.8, 1}}};
  for (const Case& c : cases) {
    // The shortest of the four unfoldings across one side face (each side's strip holds
    // the straight segment for these points).
    const double a = c.from.x, b = c.from.y, p = c.to.x, q = c.to.y;
    const double expected =
        std::min(std::min(std::hypot(p - a, b + 1 + q), std::hypot(p - a, (1 - b) + 1 + (1 - q))),
                 std::min(std::hypot(q - b, a + 1 + p), std::hypot(q - b, (1 - a) + 1 + (1 - p))));
    const GeodesicPath path = shortest_path(g, f.at(c.from), f.at(c.to));
    EXPECT_NEAR(path.length, expected, 1e-9 * expected);
    expect_bound(*f.mesh, path);
    EXPECT_LE(length(path.path.points.front().point - c.from), 1e-12);
    EXPECT_LE(length(path.path.points.back().point - c.to), 1e-12);
  }
}

TEST(Geodesic, ViaPointsJoinLegs) {
  const Fixture f(grid_cube(4));
  const GeodesicMesh g(*f.mesh);
  const MeshPoint a = f.at({0.3, 0.1, 0}), v = f.at({0.5, 0, 0.5}), b = f.at({0.7, 0.2, 1});
  const MeshPoint stops[] = {a, v, b};
  const GeodesicPath path = shortest_path(g, stops);
  const double legs = shortest_path(g, a, v).length + shortest_path(g, v, b).length;
  EXPECT_NEAR(path.length, legs, 1e-12);
  // Straight down the side face: 0.1 + 0.5 on the bottom/side, then 0.5 + 0.2 up (x moves).
  EXPECT_NEAR(path.length, std::hypot(0.2, 0.6) + std::hypot(0.2, 0.7), 1e-9);
  expect_bound(*f.mesh, path);
}

TEST(Geodesic, SphereIsNearTheGreatCircle) {
  const Fixture f(octa_sphere(120));
  ASSERT_GE(f.mesh->triangle_count(), 100000u);
  const GeodesicMesh g(*f.mesh);
  const auto on_sphere = [](double theta, double phi) {
    return Vec3d{std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta)};
  };
  Vec3d pa, pb;
  const MeshPoint a = f.at(on_sphere(1.0, 0.3), &pa), b = f.at(on_sphere(2.1, 2.6), &pb);
  const GeodesicPath path = shortest_path(g, a, b);
  const double arc = std::acos(dot(normalize(pa), normalize(pb)));
  const double chord = length(pb - pa);
  EXPECT_NEAR(path.length, arc, 0.002 * arc);
  EXPECT_GE(path.length, chord);
  expect_bound(*f.mesh, path);
}

TEST(Geodesic, ComponentsApartAndLeftOutFacesAreErrors) {
  TriangleMesh two = two_cubes_apart();
  // A third face on an existing edge (non-manifold): left out, not a crash.
  two.positions.push_back({0.5f, 0.5f, 5});
  const auto apex = static_cast<std::uint32_t>(two.positions.size() - 1);
  two.triangles.push_back({two.triangles[0][0], two.triangles[0][1], apex});
  const Fixture f(std::move(two));
  const GeodesicMesh g(*f.mesh);
  EXPECT_EQ(g.report().degenerate_faces, 1u);
  EXPECT_EQ(g.report().non_manifold_faces, 1u);
  EXPECT_FALSE(g.holds(static_cast<std::int64_t>(f.mesh->triangle_count() - 1)));
  EXPECT_THROW(shortest_path(g, f.at({0.5, 0.5, 0}), f.at({3.5, 0.5, 1})), GeodesicError);
  EXPECT_THROW(
      shortest_path(g, MeshPoint{static_cast<std::int64_t>(f.mesh->triangle_count() - 1), 0.2, 0.2},
                    f.at({0.5, 0.5, 1})),
      GeodesicError);
  // Within one component the path still works, around the left-out faces.
  const GeodesicPath path = shortest_path(g, f.at({0.5, 0.5, 0}), f.at({0.5, 0.5, 1}));
  EXPECT_NEAR(path.length, 2.0, 1e-9);
}

TEST(Geodesic, PlacementMovesPointsToTheWorld) {
  const Fixture f(grid_cube(4));
  const GeodesicMesh g(*f.mesh);
  const PathFrame frame{AffineTransform::translation({1000, -20, 3}) * AffineTransform::scaling(2),
                        1};
  const GeodesicPath local = shortest_path(g, f.at({0.3, 0.1, 0}), f.at({0.7, 0.2, 1}));
  const GeodesicPath world = shortest_path(g, f.at({0.3, 0.1, 0}), f.at({0.7, 0.2, 1}), frame);
  EXPECT_NEAR(world.length, 2 * local.length, 1e-9);
  ASSERT_EQ(world.path.points.size(), local.path.points.size());
  EXPECT_EQ(world.path.points[0].surface, 1);
  EXPECT_LE(
      length(world.path.points[0].point - frame.placement.apply_point(local.path.points[0].point)),
      1e-9);
}

// ---- sketch3d-cli geodesic ----

std::string last_line(const std::string& text) {
  std::string t = text;
  while (!t.empty() && t.back() == '\n')
    t.pop_back();
  const auto nl = t.rfind('\n');
  return nl == std::string::npos ? t : t.substr(nl + 1);
}

std::string write_off(const sketch::testing::ScratchDir& dir, const TriangleMesh& m) {
  std::ostringstream off;
  off.precision(9);
  off << "OFF\n" << m.positions.size() << " " << m.triangles.size() << " 0\n";
  for (const Vec3f& p : m.positions)
    off << p.x << " " << p.y << " " << p.z << "\n";
  for (const auto& t : m.triangles)
    off << "3 " << t[0] << " " << t[1] << " " << t[2] << "\n";
  return dir.write("cube.off", off.str());
}

TEST(GeodesicCli, PathCsvAndLength) {
  const sketch::testing::ScratchDir dir;
  const TriangleMesh cube = grid_cube(4);
  const std::string mesh = write_off(dir, cube);
  const std::string out = dir.file("path.csv").string();
  const auto r =
      sketch::testing::run_cli("geodesic --mesh '" + mesh +
                               "' --from '0.3 0.1 -0.05' --to '0.7 0.2 1.1' --out '" + out + "'");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("snapped to triangle"), std::string::npos) << r.err;
  const std::string csv = sketch::testing::read_text(out);
  EXPECT_EQ(csv.substr(0, csv.find('\n')), "index,x,y,z,triangle,b1,b2");
  const Fixture f(cube);
  const GeodesicMesh g(*f.mesh);
  const double expected = shortest_path(g, f.at({0.3, 0.1, 0}), f.at({0.7, 0.2, 1})).length;
  const std::string line = last_line(r.out);
  ASSERT_EQ(line.rfind("length ", 0), 0u) << r.out;
  EXPECT_NEAR(std::stod(line.substr(7)), expected, 1e-12);
  // One CSV row per path point; the first is the snapped --from.
  std::size_t rows = 0;
  for (char c : csv)
    rows += c == '\n';
  EXPECT_GE(rows, 3u);
  // Without --out the CSV goes to stdout, and the length is still the last line.
  const auto r2 = sketch::testing::run_cli(
      "geodesic --mesh '" + mesh + "' --from '0.3 0.1 0' --via '0.5 0 0.5' --to '0.7 0.2 1'");
  ASSERT_EQ(r2.status, 0) << r2.err;
  EXPECT_EQ(r2.out.rfind("index,x,y,z,triangle,b1,b2\n", 0), 0u);
  EXPECT_NEAR(std::stod(last_line(r2.out).substr(7)), std::hypot(0.2, 0.6) + std::hypot(0.2, 0.7),
              1e-9);
  const auto vtp = sketch::testing::run_cli("geodesic --mesh '" + mesh +
                                            "' --from '0.3 0.1 0' --to '0.7 0.2 1' --out '" +
                                            dir.file("p.vtp").string() + "'");
  ASSERT_EQ(vtp.status, 0) << vtp.err;
  EXPECT_NE(sketch::testing::read_text(dir.file("p.vtp")).find("NumberOfLines=\"1\""),
            std::string::npos);
}

TEST(GeodesicCli, BadInputIsStatusTwo) {
  const sketch::testing::ScratchDir dir;
  const std::string mesh = write_off(dir, grid_cube(2));
  auto r = sketch::testing::run_cli("geodesic --mesh '" + dir.file("missing.off").string() +
                                    "' --from '0 0 0' --to '1 1 1'");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("missing.off"), std::string::npos) << r.err;
  r = sketch::testing::run_cli("geodesic --mesh '" + mesh + "' --from '0 zero 0' --to '1 1 1'");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--from"), std::string::npos) << r.err;
  r = sketch::testing::run_cli("geodesic --mesh '" + mesh + "' --from '0 0 0'");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("to"), std::string::npos) << r.err;
  r = sketch::testing::run_cli("geodesic --mesh '" + mesh +
                               "' --from '0 0 0' --to '1 1 1' --out p.txt");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--out"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace sketch::geodesic
