// SPDX-License-Identifier: GPL-3.0-or-later
// Georeferenced scans: the same drawing on the armadillo and on copies of it moved by offsets up
// to 1e7 (UTM-like coordinates), through sketch3d-cli as a user runs it. Each copy must give
// the drawing of the original plus the offset: the same hits and misses, the same triangles on
// at least 99.9% of hits, and points within 1e-6 of the mesh's diagonal, in the document, in
// every export, and from raycast.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "cli_runner.h"
#include "sketch/mesh/off_file.h"

namespace sketch::testing {
namespace {

using Json = nlohmann::json;
using Triples = std::vector<Vec3d>;

struct Armadillo {
  TriangleMesh mesh = read_off_file(SKETCH_CGAL_MESH_DIR "/armadillo.off");
  WorldBounds box = mesh.world_bounds();
  double diagonal = length(box.diagonal());
};

const Armadillo& armadillo() {
  static const Armadillo a;
  return a;
}

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

/// The armadillo moved by `offset`, as ASCII OFF with every digit of the doubles.
void write_off(const std::string& path, const Vec3d& offset) {
  const TriangleMesh& m = armadillo().mesh;
  std::ofstream f(path);
  f << "OFF\n" << m.positions.size() << " " << m.triangle_count() << " 0\n";
  for (std::size_t i = 0; i < m.positions.size(); ++i) {
    const Vec3d p = m.world_position(i) + offset;
    f << number(p.x) << " " << number(p.y) << " " << number(p.z) << "\n";
  }
  for (const auto& t : m.triangles)
    f << "3 " << t[0] << " " << t[1] << " " << t[2] << "\n";
}

/// The same as a binary little-endian PLY with double vertex properties.
void write_double_ply(const std::string& path, const Vec3d& offset) {
  const TriangleMesh& m = armadillo().mesh;
  std::ofstream f(path, std::ios::binary);
  f << "ply\nformat binary_little_endian 1.0\ncomment moved armadillo\nelement vertex "
    << m.positions.size()
    << "\nproperty double x\nproperty double y\nproperty double z\nelement face "
    << m.triangle_count() << "\nproperty list uchar int vertex_indices\nend_header\n";
  for (std::size_t i = 0; i < m.positions.size(); ++i) {
    const Vec3d p = m.world_position(i) + offset;
    const double xyz[3] = {p.x, p.y, p.z};
    f.write(reinterpret_cast<const char*>(xyz), sizeof xyz);
  }
  for (const auto& t : m.triangles) {
    const unsigned char n = 3;
    const std::int32_t ids[3] = {static_cast<std::int32_t>(t[0]), static_cast<std::int32_t>(t[1]),
                                 static_cast<std::int32_t>(t[2])};
    f.write(reinterpret_cast<const char*>(&n), 1);
    f.write(reinterpret_cast<const char*>(ids), sizeof ids);
  }
}

Vec3d eye() {
  const Armadillo& a = armadillo();
  return a.box.center() + Vec3d{0.2, 0.1, 1.0} * a.diagonal;
}

std::string camera_json(const Vec3d& offset) {
  const Vec3d p = eye() + offset, f = armadillo().box.center() + offset;
  return "{\"position\": [" + number(p.x) + ", " + number(p.y) + ", " + number(p.z) +
         "], \"focal_point\": [" + number(f.x) + ", " + number(f.y) + ", " + number(f.z) +
         "], \"view_up\": [0, 1, 0], \"view_angle\": 30.0, \"parallel_projection\": false, "
         "\"parallel_scale\": 1.0, \"viewport\": [800, 600]}";
}

/// A zig-zag stroke across the whole view: it enters and leaves the scan many times.
std::string stroke_csv() {
  std::ostringstream s;
  s << "x,y,pressure,time\n";
  const int n = 1500;
  for (int i = 0; i < n; ++i)
    s << 40 + 720.0 * i / (n - 1) << "," << 300 + 260 * std::sin(i * 0.021) << ","
      << 0.5 + 0.3 * std::sin(i * 0.01) << "," << 0.002 * i << "\n";
  return s.str();
}

/// Rays from the eye through points spread over the scan's box (a fixed sequence).
std::string rays_text(const Vec3d& offset) {
  const Armadillo& a = armadillo();
  std::ostringstream s;
  std::uint64_t state = 12345;
  auto unit = [&state] {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return static_cast<double>(state >> 11) / 9007199254740992.0;
  };
  const Vec3d o = eye() + offset;
  for (int i = 0; i < 6000; ++i) {
    const Vec3d d = a.box.diagonal();
    const Vec3d target{a.box.lower.x + unit() * d.x, a.box.lower.y + unit() * d.y,
                       a.box.lower.z + unit() * d.z};
    const Vec3d dir = target + offset - o;
    s << number(o.x) << " " << number(o.y) << " " << number(o.z) << " " << number(dir.x) << " "
      << number(dir.y) << " " << number(dir.z) << "\n";
  }
  return s.str();
}

std::vector<std::vector<std::string>> rows_of(const std::string& text, char separator) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> cells;
    std::string cell;
    std::istringstream l(line);
    while (std::getline(l, cell, separator))
      cells.push_back(cell);
    if (!line.empty() && line.back() == separator) cells.push_back("");
    rows.push_back(cells);
  }
  return rows;
}

/// Every [x, y, z] under the keys that hold points (samples' points, curve control points,
/// markup positions, the camera's position and focal point), in document order.
void json_points(const Json& j, bool is_point_key, Triples& out) {
  if (j.is_array() && j.size() == 3 && j[0].is_number() && j[1].is_number() && j[2].is_number()) {
    if (is_point_key) out.push_back({j[0].get<double>(), j[1].get<double>(), j[2].get<double>()});
    return;
  }
  if (j.is_array()) {
    for (const Json& e : j)
      json_points(e, is_point_key, out);
  } else if (j.is_object()) {
    for (const auto& [key, value] : j.items())
      json_points(value,
                  key == "points" || key == "segments" || key == "position" || key == "focal_point",
                  out);
  }
}

Triples obj_points(const std::string& text) {
  Triples out;
  for (const auto& r : rows_of(text, ' '))
    if (r.size() == 4 && r[0] == "v")
      out.push_back({std::stod(r[1]), std::stod(r[2]), std::stod(r[3])});
  return out;
}

Triples csv_points(const std::string& text) {
  const auto rows = rows_of(text, ',');
  Triples out;
  if (rows.empty()) return out;
  std::size_t x = 0;
  while (x < rows[0].size() && rows[0][x] != "x")
    ++x;
  for (std::size_t i = 1; i < rows.size(); ++i)
    out.push_back({std::stod(rows[i][x]), std::stod(rows[i][x + 1]), std::stod(rows[i][x + 2])});
  return out;
}

Triples vtp_points(const std::string& text) {
  const auto name = text.find("Name=\"Points\"");
  const auto start = text.find('>', name) + 1;
  std::istringstream in(text.substr(start, text.find("</DataArray>", start) - start));
  Triples out;
  for (Vec3d p; in >> p.x >> p.y >> p.z;)
    out.push_back(p);
  return out;
}

/// What one drawing gives: the projected samples, the document, its exports, the raycast.
struct Drawing {
  std::vector<std::vector<std::string>> samples;
  Json document;
  Triples obj, csv, vtp, markups;
  std::vector<std::vector<std::string>> hits;
};

Drawing draw(const ScratchDir& dir, const std::string& mesh, const Vec3d& offset) {
  const std::string tag = std::filesystem::path(mesh).stem().string();
  const std::string camera = dir.write(tag + ".camera.json", camera_json(offset));
  const std::string stroke = dir.write("stroke.csv", stroke_csv());
  const std::string rays = dir.write(tag + ".rays", rays_text(offset));
  auto out = [&](const std::string& ext) { return dir.file(tag + ext).string(); };
  const std::string base =
      "project --mesh '" + mesh + "' --camera '" + camera + "' --stroke '" + stroke + "' --out '";
  Drawing d;
  CliResult r = run_cli(base + out(".hits.csv") + "'");
  EXPECT_EQ(r.status, 0) << r.err;
  d.samples = rows_of(read_text(out(".hits.csv")), ',');
  r = run_cli(base + out(".sketch.json") + "'");
  EXPECT_EQ(r.status, 0) << r.err;
  d.document = Json::parse(read_text(out(".sketch.json")));
  for (const std::string format : {"obj", "csv", "vtp", "mrk.json"}) {
    r = run_cli("export '" + out(".sketch.json") + "' --format " + format + " --out '" +
                out("." + format) + "'");
    EXPECT_EQ(r.status, 0) << format << ": " << r.err;
  }
  d.obj = obj_points(read_text(out(".obj")));
  d.csv = csv_points(read_text(out(".csv")));
  d.vtp = vtp_points(read_text(out(".vtp")));
  json_points(Json::parse(read_text(out(".mrk.json"))), false, d.markups);
  r = run_cli("raycast --mesh '" + mesh + "' --rays '" + rays + "' --out '" + out(".out") + "'");
  EXPECT_EQ(r.status, 0) << r.err;
  d.hits = rows_of(read_text(out(".out")), ' ');
  return d;
}

double tolerance() {
  return 1e-6 * armadillo().diagonal;
}

void expect_moved(const Triples& original, const Triples& moved, const Vec3d& offset,
                  const std::string& what) {
  ASSERT_EQ(moved.size(), original.size()) << what;
  ASSERT_GT(original.size(), 10u) << what;
  double worst = 0;
  for (std::size_t i = 0; i < original.size(); ++i)
    worst = std::max(worst, length(moved[i] - offset - original[i]));
  EXPECT_LE(worst, tolerance()) << what << ": farthest point off by " << worst;
}

void expect_same_drawing(const Drawing& a, const Drawing& b, const Vec3d& offset) {
  // Projected samples: index,hit,x,y,z,surface,triangle,b1,b2.
  ASSERT_EQ(a.samples.size(), b.samples.size());
  std::size_t hits = 0, same_triangle = 0;
  Triples pa, pb;
  for (std::size_t i = 1; i < a.samples.size(); ++i) {
    ASSERT_EQ(a.samples[i][1], b.samples[i][1]) << "sample " << i << ": hit or miss differs";
    if (a.samples[i][1] != "1") continue;
    ++hits;
    same_triangle += a.samples[i][6] == b.samples[i][6] ? 1 : 0;
    pa.push_back(
        {std::stod(a.samples[i][2]), std::stod(a.samples[i][3]), std::stod(a.samples[i][4])});
    pb.push_back(
        {std::stod(b.samples[i][2]), std::stod(b.samples[i][3]), std::stod(b.samples[i][4])});
  }
  ASSERT_GT(hits, 300u);
  ASSERT_LT(hits, a.samples.size() - 100) << "the stroke should also miss the scan";
  EXPECT_GE(same_triangle, hits * 0.999) << same_triangle << " of " << hits;
  expect_moved(pa, pb, offset, "projected samples");

  Triples da, db;
  json_points(a.document, false, da);
  json_points(b.document, false, db);
  expect_moved(da, db, offset, "document points, curve and camera");
  ASSERT_EQ(a.document["annotations"].size(), b.document["annotations"].size());
  for (std::size_t s = 0; s < a.document["annotations"].size(); ++s) {
    const Json &sa = a.document["annotations"][s], &sb = b.document["annotations"][s];
    ASSERT_EQ(sa["points"].size(), sb["points"].size());
    for (std::size_t i = 0; i < sa["points"].size(); ++i)
      ASSERT_EQ(sa["points"][i].is_null(), sb["points"][i].is_null()) << "point " << i;
    EXPECT_NEAR(sa["length"].get<double>(), sb["length"].get<double>(), tolerance());
  }
  expect_moved(a.obj, b.obj, offset, "OBJ export");
  expect_moved(a.csv, b.csv, offset, "CSV export");
  expect_moved(a.vtp, b.vtp, offset, "VTP export");
  expect_moved(a.markups, b.markups, offset, "3D Slicer markups export");

  // raycast: "1 t triangle b1 b2" or "0 -1 -1 0 0"; the direction's length is the eye's
  // distance to the target, so t * |d| is a distance.
  ASSERT_EQ(a.hits.size(), b.hits.size());
  std::size_t ray_hits = 0, ray_same = 0;
  double worst = 0;
  for (std::size_t i = 0; i < a.hits.size(); ++i) {
    ASSERT_EQ(a.hits[i][0], b.hits[i][0]) << "ray " << i << ": hit or miss differs";
    if (a.hits[i][0] != "1") continue;
    ++ray_hits;
    ray_same += a.hits[i][2] == b.hits[i][2] ? 1 : 0;
    worst = std::max(worst, std::abs(std::stod(a.hits[i][1]) - std::stod(b.hits[i][1])));
  }
  ASSERT_GT(ray_hits, 1000u);
  EXPECT_GE(ray_same, ray_hits * 0.999) << ray_same << " of " << ray_hits;
  EXPECT_LE(worst * 1.6 * armadillo().diagonal, tolerance()) << "t off by " << worst;
}

class Georeferenced : public ::testing::TestWithParam<Vec3d> {};

TEST_P(Georeferenced, MovedScanGivesTheSameDrawingPlusTheOffset) {
  const ScratchDir dir;
  const Vec3d offset = GetParam();
  const Drawing original = draw(dir, SKETCH_CGAL_MESH_DIR "/armadillo.off", {});
  const std::string off = dir.file("moved.off").string();
  write_off(off, offset);
  expect_same_drawing(original, draw(dir, off, offset), offset);
  const std::string ply = dir.file("moved_ply.ply").string();
  write_double_ply(ply, offset);
  expect_same_drawing(original, draw(dir, ply, offset), offset);
}

INSTANTIATE_TEST_SUITE_P(Offsets, Georeferenced,
                         ::testing::Values(Vec3d{500000, 4000000, 100},
                                           Vec3d{-3141592.65, 2718281.83, -1414.21},
                                           Vec3d{1e7, -1e7, 1e7}),
                         [](const auto& info) { return "offset" + std::to_string(info.index); });

TEST(Georeferenced, InfoShowsTheOriginTheVerticesAreStoredFrom) {
  const ScratchDir dir;
  const std::string off = dir.file("utm.off").string();
  write_off(off, {500000, 4000000, 100});
  const CliResult r = run_cli("info --mesh '" + off + "'");
  ASSERT_EQ(r.status, 0) << r.err;
  const Vec3d c = armadillo().box.center() + Vec3d{500000, 4000000, 100};
  // The armadillo is about 150 units across: the origin is its centre rounded to hundreds.
  char expected[128];
  std::snprintf(expected, sizeof expected, "origin: %.17g %.17g %.17g\n",
                std::round(c.x / 100) * 100, std::round(c.y / 100) * 100,
                std::round(c.z / 100) * 100);
  EXPECT_NE(r.out.find(expected), std::string::npos) << r.out << "expected " << expected;
  const CliResult near = run_cli("info --mesh '" SKETCH_CGAL_MESH_DIR "/armadillo.off'");
  EXPECT_NE(near.out.find("origin: 0 0 0\n"), std::string::npos) << near.out;
}

TEST(Georeferenced, ValuesThatDoNotFitAreErrorsNamingFileAndLine) {
  const ScratchDir dir;
  const std::string off = dir.write("far.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1e39 0\n3 0 1 2\n");
  CliResult r = run_cli("info --mesh '" + off + "'");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("far.off:5:"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("1e39"), std::string::npos) << r.err;
  const std::string rays = dir.write("far.rays", "0 0 5 0 0 -1\n0 0 1e300 0 0 -1\n");
  r = run_cli("raycast --mesh '" SKETCH_CGAL_MESH_DIR "/armadillo.off' --rays '" + rays + "'");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("far.rays:2:"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("too large"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace sketch::testing
