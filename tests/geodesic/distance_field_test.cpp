// SPDX-License-Identifier: GPL-3.0-or-later
// Heat-method distance fields (app/geodesic/distance_field.h): against the great circle on a
// sphere and the straight line on a flat grid, several sources, parts without a source, and
// `sketch3d-cli distance` as a user runs it.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "cli_runner.h"
#include "geodesic/distance_field.h"
#include "geodesic_test_meshes.h"

namespace sketch::geodesic {
namespace {

using namespace sketch::geodesic::testing;

Vec3d on_sphere(double theta, double phi) {
  return {std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta)};
}

/// The flat square [0,1]^2 (z = 0) as an n x n grid of quads, each split in two.
TriangleMesh flat_grid(int n) {
  TriangleMesh m;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i)
      m.positions.push_back(
          Vec3f{static_cast<float>(i) / static_cast<float>(n), static_cast<float>(j) / n, 0});
  const auto at = [&](int i, int j) { return static_cast<std::uint32_t>(j * (n + 1) + i); };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      // Alternate the diagonal so the grid has no preferred direction.
      if ((i + j) % 2 == 0) {
        m.triangles.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1)});
        m.triangles.push_back({at(i, j), at(i + 1, j + 1), at(i, j + 1)});
      } else {
        m.triangles.push_back({at(i, j), at(i + 1, j), at(i, j + 1)});
        m.triangles.push_back({at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)});
      }
    }
  return m;
}

struct Errors {
  double max_relative = 0;  ///< over vertices at least `near` from the source
  double mean_relative = 0;
  double max_absolute = 0;  ///< over every vertex
};

/// The field against `exact(vertex)`; relative errors only where exact >= near.
template <class Exact>
Errors compare(const std::vector<double>& field, Exact exact, double near) {
  Errors e;
  std::size_t n = 0;
  for (std::uint32_t v = 0; v < field.size(); ++v) {
    const double x = exact(v);
    EXPECT_TRUE(std::isfinite(field[v])) << "vertex " << v;
    e.max_absolute = std::max(e.max_absolute, std::abs(field[v] - x));
    if (x < near) continue;
    const double r = std::abs(field[v] - x) / x;
    e.max_relative = std::max(e.max_relative, r);
    e.mean_relative += r;
    ++n;
  }
  if (n > 0) e.mean_relative /= static_cast<double>(n);
  return e;
}

TEST(DistanceField, SphereIsNearTheGreatCircle) {
  // levels: triangles (8 levels^2), the largest relative error allowed beyond 0.3 rad, and the
  // mean. Measured (Intrinsic_Delaunay, CGAL 5.5.1): see docs/geodesics.md.
  struct Case {
    int levels;
    double max_relative, mean_relative;
  };
  for (const Case c : {Case{8, 0.08, 0.03}, Case{32, 0.035, 0.012}, Case{96, 0.025, 0.009}}) {
    const Fixture f(octa_sphere(c.levels));
    DistanceField field(*f.mesh);
    EXPECT_EQ(field.report().faces_left_out(), 0u);
    EXPECT_EQ(field.part_count(), 1u);
    const MeshPoint p[1] = {f.at(on_sphere(1.0, 0.3))};
    std::vector<SourceVertex> moved;
    const std::vector<double> d = field.distances_from(p, &moved);
    ASSERT_EQ(d.size(), f.mesh->positions.size());
    ASSERT_EQ(moved.size(), 1u);
    const Vec3d s = normalize(Vec3d(f.mesh->positions[moved[0].vertex]));
    EXPECT_EQ(d[moved[0].vertex], 0);
    const Errors e = compare(
        d,
        [&](std::uint32_t v) {
          return std::acos(std::clamp(dot(s, normalize(Vec3d(f.mesh->positions[v]))), -1.0, 1.0));
        },
        0.3);
    std::printf("sphere %zu triangles: max relative %.4f, mean relative %.4f, max abs %.4f rad\n",
                f.mesh->triangle_count(), e.max_relative, e.mean_relative, e.max_absolute);
    EXPECT_LE(e.max_relative, c.max_relative) << c.levels;
    EXPECT_LE(e.mean_relative, c.mean_relative) << c.levels;
  }
}

TEST(DistanceField, FlatGridIsEuclidean) {
  const Fixture f(flat_grid(64));
  DistanceField field(*f.mesh);
  const MeshPoint p[1] = {f.at({0.3, 0.4, 0.01})};
  std::vector<SourceVertex> moved;
  const std::vector<double> d = field.distances_from(p, &moved);
  const Vec3d s(f.mesh->positions[moved[0].vertex]);
  // The source moved to the nearest grid corner: (0.3, 0.4) is 0.3 * 64 = 19.2, 25.6 cells in.
  EXPECT_NEAR(s.x, 19.0 / 64, 1e-6);
  EXPECT_NEAR(s.y, 26.0 / 64, 1e-6);
  EXPECT_NEAR(moved[0].moved, std::hypot(0.3 - 19.0 / 64, 0.4 - 26.0 / 64), 1e-6);
  // Any point goes to the nearest corner of its triangle, which on this grid is the nearest
  // vertex of all.
  for (const Vec3d q : {Vec3d{0.71, 0.23, 0}, Vec3d{0.52, 0.885, 0}, Vec3d{0.105, 0.6, 0},
                        Vec3d{0.4, 0.013, 0}, Vec3d{0.93, 0.47, 0}}) {
    const SourceVertex sv = field.source_vertex(f.at(q));
    double nearest = std::numeric_limits<double>::infinity();
    for (const Vec3f& v : f.mesh->positions)
      nearest = std::min(nearest, length(Vec3d(v) - q));
    EXPECT_NEAR(sv.moved, nearest, 1e-6) << q.x << " " << q.y;
    EXPECT_NEAR(length(Vec3d(f.mesh->positions[sv.vertex]) - q), nearest, 1e-6);
  }
  const Errors e = compare(
      d, [&](std::uint32_t v) { return length(Vec3d(f.mesh->positions[v]) - s); }, 0.1);
  std::printf("flat grid %zu triangles: max relative %.4f, mean relative %.4f, max abs %.4f\n",
              f.mesh->triangle_count(), e.max_relative, e.mean_relative, e.max_absolute);
  EXPECT_LE(e.max_relative, 0.07);
  EXPECT_LE(e.mean_relative, 0.015);
}

TEST(DistanceField, TwoSourcesGiveTheNearer) {
  const Fixture f(octa_sphere(32));
  DistanceField field(*f.mesh);
  const MeshPoint a = f.at(on_sphere(0.7, 0.2)), b = f.at(on_sphere(2.2, 2.9));
  const MeshPoint both[2] = {a, b};
  const std::vector<double> da = field.distances_from(std::span(&a, 1));
  const std::vector<double> db = field.distances_from(std::span(&b, 1));
  const std::vector<double> d = field.distances_from(both);
  double worst = 0;
  for (std::size_t v = 0; v < d.size(); ++v)
    worst = std::max(worst, std::abs(d[v] - std::min(da[v], db[v])));
  std::printf("two sources: max |field - min(field a, field b)| %.4f rad\n", worst);
  EXPECT_LE(worst, 0.035);  // 1.1% of the half circumference: the ridge where they meet
  // The field is reused: the first field again is the same as before.
  EXPECT_EQ(field.distances_from(std::span(&a, 1)), da);
}

TEST(DistanceField, PartsWithoutASourceHaveNoDistance) {
  TriangleMesh two = two_cubes_apart();
  two.positions.push_back({9, 9, 9});  // on no face
  const Fixture f(std::move(two));
  DistanceField field(*f.mesh);
  EXPECT_EQ(field.report().degenerate_faces, 1u);
  EXPECT_EQ(field.part_count(), 2u);
  const MeshPoint p[1] = {f.at({0.5, 0.5, 0})};
  const std::vector<double> d = field.distances_from(p);
  std::size_t finite = 0;
  for (std::uint32_t v = 0; v < d.size(); ++v) {
    const bool first_cube = v < grid_cube(2).positions.size();
    EXPECT_EQ(std::isfinite(d[v]), first_cube) << "vertex " << v;
    finite += std::isfinite(d[v]);
  }
  EXPECT_EQ(finite, grid_cube(2).positions.size());
  EXPECT_FALSE(field.holds_vertex(static_cast<std::uint32_t>(d.size() - 1)));
  // The far corner of the cube, (1, 1, 1) from (0.5, 0.5, 0): 1.5 across the bottom and up a side.
  // A source on each cube: every vertex on a face has a distance.
  const MeshPoint q[2] = {f.at({0.5, 0.5, 0}), f.at({3.5, 0.5, 0})};
  const std::vector<double> d2 = field.distances_from(q);
  for (std::uint32_t v = 0; v + 1 < d2.size(); ++v)
    EXPECT_TRUE(std::isfinite(d2[v])) << "vertex " << v;
  // A source on the degenerate triangle is an error.
  const MeshPoint bad[1] = {
      MeshPoint{static_cast<std::int64_t>(f.mesh->triangle_count() - 1), 0.2, 0.2}};
  EXPECT_THROW(field.distances_from(bad), GeodesicError);
  EXPECT_THROW(field.distances_from(std::span<const MeshPoint>()), GeodesicError);
}

// ---- sketch3d-cli distance ----

std::string last_line(const std::string& text) {
  std::string t = text;
  while (!t.empty() && t.back() == '\n')
    t.pop_back();
  const auto nl = t.rfind('\n');
  return nl == std::string::npos ? t : t.substr(nl + 1);
}

std::string write_mesh_off(const sketch::testing::ScratchDir& dir, const std::string& name,
                           const TriangleMesh& m) {
  std::ostringstream off;
  off.precision(9);
  off << "OFF\n" << m.positions.size() << " " << m.triangles.size() << " 0\n";
  for (const Vec3f& p : m.positions)
    off << p.x << " " << p.y << " " << p.z << "\n";
  for (const auto& t : m.triangles)
    off << "3 " << t[0] << " " << t[1] << " " << t[2] << "\n";
  return dir.write(name, off.str());
}

std::string attribute(const std::string& xml, const std::string& name) {
  const auto at = xml.find(name + "=\"");
  if (at == std::string::npos) return "";
  const auto start = at + name.size() + 2;
  return xml.substr(start, xml.find('"', start) - start);
}

/// The Float64 values of an inline binary (base64, UInt64 header) DataArray named `name`.
std::vector<double> binary_array(const std::string& xml, const std::string& name) {
  const auto tag = xml.find("Name=\"" + name + "\"");
  if (tag == std::string::npos) return {};
  EXPECT_NE(xml.substr(tag, xml.find('>', tag) - tag).find("format=\"binary\""), std::string::npos);
  const auto start = xml.find('>', tag) + 1;
  const std::string text = xml.substr(start, xml.find('<', start) - start);
  std::string bytes;
  std::uint32_t bits = 0;
  int count = 0;
  for (char c : text) {
    int v;
    if (c >= 'A' && c <= 'Z')
      v = c - 'A';
    else if (c >= 'a' && c <= 'z')
      v = c - 'a' + 26;
    else if (c >= '0' && c <= '9')
      v = c - '0' + 52;
    else if (c == '+')
      v = 62;
    else if (c == '/')
      v = 63;
    else
      continue;  // whitespace, padding
    bits = bits << 6 | static_cast<std::uint32_t>(v);
    count += 6;
    if (count >= 8) {
      count -= 8;
      bytes += static_cast<char>((bits >> count) & 0xff);
    }
  }
  std::uint64_t n = 0;
  EXPECT_GE(bytes.size(), 8u);
  std::memcpy(&n, bytes.data(), 8);
  EXPECT_EQ(n + 8, bytes.size());
  std::vector<double> out(n / 8);
  std::memcpy(out.data(), bytes.data() + 8, out.size() * 8);
  return out;
}

TEST(DistanceCli, WritesTheFieldAndItsMaximum) {
  const sketch::testing::ScratchDir dir;
  const TriangleMesh sphere = octa_sphere(16);
  const std::string mesh = write_mesh_off(dir, "sphere.off", sphere);
  const std::string out = dir.file("field.vtp").string();
  const auto r = sketch::testing::run_cli("distance --mesh '" + mesh +
                                          "' --from '0 0 1.05' --out '" + out + "' --spacing 0.5");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("snapped to triangle"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("source 1 moved"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("precomputation"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("Intrinsic_Delaunay"), std::string::npos) << r.err;
  const std::string vtp = sketch::testing::read_text(out);
  EXPECT_EQ(attribute(vtp, "NumberOfPoints"), std::to_string(sphere.positions.size()));
  EXPECT_EQ(attribute(vtp, "NumberOfPolys"), std::to_string(sphere.triangles.size()));
  const std::vector<double> d = binary_array(vtp, "geodesic_distance");
  ASSERT_EQ(d.size(), sphere.positions.size());
  // (0, 0, 1) is a vertex: the source did not move. The field is the great circle, roughly.
  double max = 0;
  for (std::size_t v = 0; v < d.size(); ++v) {
    ASSERT_TRUE(std::isfinite(d[v]));
    max = std::max(max, d[v]);
    EXPECT_NEAR(d[v], std::acos(std::clamp(static_cast<double>(sphere.positions[v].z), -1.0, 1.0)),
                0.06);
  }
  const std::string line = last_line(r.out);
  ASSERT_EQ(line.rfind("distance max ", 0), 0u) << r.out;
  EXPECT_DOUBLE_EQ(std::stod(line.substr(13)), max);
  EXPECT_NEAR(max, M_PI, 0.1);
  // Iso-lines every 0.5: levels 0.5 ... 3.0, in field.isolines.vtp.
  const std::string iso = sketch::testing::read_text(dir.file("field.isolines.vtp"));
  EXPECT_NE(r.err.find("6 iso-lines every 0.5"), std::string::npos) << r.err;
  EXPECT_GT(std::stoul(attribute(iso, "NumberOfLines")), 6u * 16);
}

TEST(DistanceCli, PartsWithoutASourceAreNamed) {
  const sketch::testing::ScratchDir dir;
  const std::string mesh = write_mesh_off(dir, "two.off", two_cubes_apart());
  const auto r =
      sketch::testing::run_cli("distance --mesh '" + mesh + "' --from '0.5 0.5 0' --out '" +
                               dir.file("f.vtp").string() + "'");
  ASSERT_EQ(r.status, 0) << r.err;
  // The second cube's 26 vertices (26-51) have no distance.
  EXPECT_NE(r.err.find("26 vertices have no distance (NaN)"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("vertices 26-51"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("1 faces left out (1 degenerate"), std::string::npos) << r.err;
  const std::vector<double> d =
      binary_array(sketch::testing::read_text(dir.file("f.vtp")), "geodesic_distance");
  ASSERT_EQ(d.size(), 52u);
  EXPECT_TRUE(std::isfinite(d[0]));
  EXPECT_TRUE(std::isnan(d[30]));
}

TEST(DistanceCli, BadInputIsStatusTwo) {
  const sketch::testing::ScratchDir dir;
  const std::string mesh = write_mesh_off(dir, "cube.off", grid_cube(2));
  const std::string out = " --out '" + dir.file("f.vtp").string() + "'";
  auto r = sketch::testing::run_cli("distance --mesh '" + dir.file("missing.off").string() +
                                    "' --from '0 0 0'" + out);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("missing.off"), std::string::npos) << r.err;
  r = sketch::testing::run_cli("distance --mesh '" + mesh + "' --from '0 zero 0'" + out);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--from"), std::string::npos) << r.err;
  r = sketch::testing::run_cli("distance --mesh '" + mesh + "' --from '0 0 0' --from '1 1'" + out);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--from"), std::string::npos) << r.err;
  r = sketch::testing::run_cli("distance --mesh '" + mesh + "'" + out);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--from"), std::string::npos) << r.err;
  r = sketch::testing::run_cli("distance --mesh '" + mesh + "' --from '0 0 0' --out f.txt");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--out"), std::string::npos) << r.err;
  r = sketch::testing::run_cli("distance --mesh '" + mesh + "' --from '0 0 0'");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("out"), std::string::npos) << r.err;
  r = sketch::testing::run_cli("distance --mesh '" + mesh + "' --from '0 0 0' --spacing -1" + out);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--spacing"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir.file("f.vtp")));
}

}  // namespace
}  // namespace sketch::geodesic
