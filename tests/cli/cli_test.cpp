// SPDX-License-Identifier: GPL-3.0-or-later
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <random>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include "cli_runner.h"

namespace sketch::testing {
namespace {

// The cube [-1, 1]^3 as 8 vertices and 6 quads; 12 triangles after fan triangulation.
const std::array<std::array<double, 3>, 8> kCubeVertices = {{{-1, -1, -1},
                                                             {1, -1, -1},
                                                             {1, 1, -1},
                                                             {-1, 1, -1},
                                                             {-1, -1, 1},
                                                             {1, -1, 1},
                                                             {1, 1, 1},
                                                             {-1, 1, 1}}};
const std::array<std::array<int, 4>, 6> kCubeQuads = {
    {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {2, 3, 7, 6}, {1, 2, 6, 5}, {0, 4, 7, 3}}};

std::string cube_off() {
  std::ostringstream s;
  s << "OFF\n8 6 0\n";
  for (auto& v : kCubeVertices)
    s << v[0] << " " << v[1] << " " << v[2] << "\n";
  for (auto& q : kCubeQuads)
    s << "4 " << q[0] << " " << q[1] << " " << q[2] << " " << q[3] << "\n";
  return s.str();
}

std::string cube_ply() {
  std::ostringstream s;
  s << "ply\nformat ascii 1.0\nelement vertex 8\nproperty float x\nproperty float y\n"
       "property float z\nelement face 6\nproperty list uchar int vertex_indices\nend_header\n";
  for (auto& v : kCubeVertices)
    s << v[0] << " " << v[1] << " " << v[2] << "\n";
  for (auto& q : kCubeQuads)
    s << "4 " << q[0] << " " << q[1] << " " << q[2] << " " << q[3] << "\n";
  return s.str();
}

std::string cube_obj() {
  std::ostringstream s;
  for (auto& v : kCubeVertices)
    s << "v " << v[0] << " " << v[1] << " " << v[2] << "\n";
  for (auto& q : kCubeQuads)
    s << "f " << q[0] + 1 << " " << q[1] + 1 << " " << q[2] + 1 << " " << q[3] + 1 << "\n";
  return s.str();
}

std::string cube_vtk() {
  std::ostringstream s;
  s << "# vtk DataFile Version 3.0\ncube\nASCII\nDATASET POLYDATA\nPOINTS 8 float\n";
  for (auto& v : kCubeVertices)
    s << v[0] << " " << v[1] << " " << v[2] << "\n";
  s << "POLYGONS 6 30\n";
  for (auto& q : kCubeQuads)
    s << "4 " << q[0] << " " << q[1] << " " << q[2] << " " << q[3] << "\n";
  return s.str();
}

std::string cube_stl() {
  std::ostringstream s;
  s << "solid cube\n";
  for (auto& q : kCubeQuads)
    for (int k = 2; k < 4; ++k) {
      s << " facet normal 0 0 0\n  outer loop\n";
      for (int i : {q[0], q[k - 1], q[k]})
        s << "   vertex " << kCubeVertices[i][0] << " " << kCubeVertices[i][1] << " "
          << kCubeVertices[i][2] << "\n";
      s << "  endloop\n endfacet\n";
    }
  s << "endsolid cube\n";
  return s.str();
}

struct Ray6 {
  double o[3], d[3];
};

std::vector<Ray6> random_rays(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<Ray6> rays;
  for (int i = 0; i < n; ++i) {
    Ray6 r;
    for (int a = 0; a < 3; ++a)
      r.o[a] = u(rng) * 4;
    for (int a = 0; a < 3; ++a)
      r.d[a] = u(rng) * 1.2 - r.o[a];  // mostly towards the cube
    rays.push_back(r);
  }
  return rays;
}

std::string rays_text(const std::vector<Ray6>& rays) {
  std::ostringstream s;
  s.precision(17);
  for (auto& r : rays)
    s << r.o[0] << " " << r.o[1] << " " << r.o[2] << " " << r.d[0] << " " << r.d[1] << " " << r.d[2]
      << "\n";
  return s.str();
}

/// Exact closest entry into [-1,1]^3 for an origin outside it; negative when missed.
double cube_entry(const Ray6& r) {
  double t0 = 0, t1 = INFINITY;
  for (int a = 0; a < 3; ++a) {
    const double lo = (-1 - r.o[a]) / r.d[a], hi = (1 - r.o[a]) / r.d[a];
    t0 = std::max(t0, std::min(lo, hi));
    t1 = std::min(t1, std::max(lo, hi));
  }
  return t0 <= t1 ? t0 : -1;
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream s(text);
  for (std::string l; std::getline(s, l);)
    lines.push_back(l);
  return lines;
}

TEST(CliRaycast, HitsAreWhereTheGeometrySays) {
  const ScratchDir dir;
  const std::string mesh = dir.write("cube.off", cube_off());
  const auto rays = random_rays(2000, 1);
  const std::string rays_path = dir.write("rays.txt", rays_text(rays));
  const CliResult r = run_cli("raycast --mesh '" + mesh + "' --rays '" + rays_path + "'");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("raycast: 12 triangles"), std::string::npos) << r.err;
  const auto lines = lines_of(r.out);
  ASSERT_EQ(lines.size(), rays.size());
  int hits = 0, misses = 0;
  for (std::size_t i = 0; i < rays.size(); ++i) {
    const double expected = cube_entry(rays[i]);
    if (expected < 0 ||
        std::max({std::abs(rays[i].o[0]), std::abs(rays[i].o[1]), std::abs(rays[i].o[2])}) < 1) {
      if (expected < 0) {
        EXPECT_EQ(lines[i], "0 -1 -1 0 0") << "ray " << i;
        ++misses;
      }
      continue;
    }
    std::istringstream s(lines[i]);
    int flag, tri;
    double t, b1, b2;
    ASSERT_TRUE(s >> flag >> t >> tri >> b1 >> b2) << lines[i];
    ASSERT_EQ(flag, 1) << "ray " << i;
    EXPECT_NEAR(t, expected, 1e-5 * expected);
    // The triangle named is on the face the point lies on, and the barycentrics rebuild it.
    const auto& q = kCubeQuads[tri / 2];
    const int k = tri % 2 + 2;
    const int v[3] = {q[0], q[k - 1], q[k]};
    for (int a = 0; a < 3; ++a) {
      const double p = rays[i].o[a] + t * rays[i].d[a];
      const double from_bary = (1 - b1 - b2) * kCubeVertices[v[0]][a] +
                               b1 * kCubeVertices[v[1]][a] + b2 * kCubeVertices[v[2]][a];
      EXPECT_NEAR(p, from_bary, 1e-5) << "ray " << i << " axis " << a;
    }
    ++hits;
  }
  EXPECT_GT(hits, 500);
  EXPECT_GT(misses, 100);
}

TEST(CliRaycast, EveryFormatGivesTheSameAnswers) {
  const ScratchDir dir;
  const std::string rays = dir.write("rays.txt", rays_text(random_rays(500, 2)));
  const CliResult off =
      run_cli("raycast --mesh '" + dir.write("cube.off", cube_off()) + "' --rays '" + rays + "'");
  ASSERT_EQ(off.status, 0) << off.err;
  for (const auto& [name, text] :
       std::vector<std::pair<std::string, std::string>>{{"cube.ply", cube_ply()},
                                                        {"cube.obj", cube_obj()},
                                                        {"cube.vtk", cube_vtk()},
                                                        {"cube.stl", cube_stl()}}) {
    const CliResult r =
        run_cli("raycast --mesh '" + dir.write(name, text) + "' --rays '" + rays + "'");
    ASSERT_EQ(r.status, 0) << name << ": " << r.err;
    EXPECT_EQ(r.out, off.out) << name;
  }
}

TEST(CliRaycast, BuildersAndAnyHitAgree) {
  const ScratchDir dir;
  const std::string mesh = dir.write("cube.off", cube_off());
  const std::string rays = dir.write("rays.txt", rays_text(random_rays(1000, 3)));
  const std::string base = "raycast --mesh '" + mesh + "' --rays '" + rays + "'";
  const CliResult sah = run_cli(base);
  const CliResult median =
      run_cli(base + " --builder median --out '" + dir.file("median.txt").string() + "'");
  ASSERT_EQ(median.status, 0) << median.err;
  EXPECT_EQ(read_text(dir.file("median.txt")), sah.out);
  const CliResult any = run_cli(base + " --any-hit");
  ASSERT_EQ(any.status, 0);
  const auto a = lines_of(any.out), s = lines_of(sah.out);
  ASSERT_EQ(a.size(), s.size());
  for (std::size_t i = 0; i < a.size(); ++i)
    EXPECT_EQ(a[i], s[i].substr(0, 1)) << i;
}

TEST(CliErrors, BadRayLineNamesFileAndLine) {
  const ScratchDir dir;
  const std::string mesh = dir.write("cube.off", cube_off());
  const std::string rays = dir.write("rays.txt", "0 0 5 0 0 -1\n# comment\n0 0 5 0 zero -1\n");
  const CliResult r = run_cli("raycast --mesh '" + mesh + "' --rays '" + rays + "'");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find(rays + ":3: 'zero' is not a number"), std::string::npos) << r.err;
  const std::string few = dir.write("few.txt", "0 0 5 0 0\n");
  EXPECT_NE(
      run_cli("raycast --mesh '" + mesh + "' --rays '" + few + "'").err.find(":1: expected six"),
      std::string::npos);
  const std::string zero = dir.write("zero.txt", "0 0 5 0 0 0\n");
  EXPECT_NE(
      run_cli("raycast --mesh '" + mesh + "' --rays '" + zero + "'").err.find("direction is zero"),
      std::string::npos);
}

TEST(CliErrors, BadMeshFilesNameTheFile) {
  const ScratchDir dir;
  const std::string rays = dir.write("rays.txt", "0 0 5 0 0 -1\n");
  const auto expect_error = [&](const std::string& mesh, const std::string& what) {
    const CliResult r = run_cli("raycast --mesh '" + mesh + "' --rays '" + rays + "'");
    EXPECT_EQ(r.status, 2) << mesh;
    EXPECT_NE(r.err.find(mesh), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(what), std::string::npos) << r.err;
  };
  expect_error(dir.file("missing.off").string(), "cannot open file");
  expect_error(dir.write("empty.ply", ""), "file is empty");
  expect_error(dir.write("cube.xyz", "1 2 3\n"), "unknown mesh format '.xyz'");
  expect_error(dir.write("bad.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 9\n"),
               ":6: face 0: vertex index '9'");
  expect_error(dir.write("garbage.ply", "this is not a ply file\n"),
               "garbage.ply:1: not a PLY file");
  expect_error(dir.write("points.obj", "v 0 0 0\nv 1 0 0\n"), "holds no triangles");
}

// A directory given as a mesh is named as one, whatever its name ends in (and whichever reader,
// ours or VTK's, that ending picks).
TEST(CliErrors, ADirectoryIsNotAMeshFile) {
  const ScratchDir dir;
  for (const char* name : {"scan.ply", "scan.obj", "scan.off", "scan.stl", "scan.vtp", "scan"}) {
    const std::filesystem::path folder = dir.file(name);
    std::filesystem::create_directory(folder);
    const CliResult r = run_cli("info --mesh '" + folder.string() + "'");
    EXPECT_EQ(r.status, 2) << name;
    EXPECT_NE(r.err.find(folder.string() + ": is a directory, not a mesh file"), std::string::npos)
        << r.err;
  }
}

TEST(CliErrors, UsageMistakes) {
  EXPECT_EQ(run_cli("").status, 2);
  EXPECT_EQ(run_cli("frobnicate").status, 2);
  const CliResult r = run_cli("raycast --rays x");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("missing required option --mesh"), std::string::npos);
  EXPECT_NE(run_cli("raycast --mesh a --rays b --builder kd").err.find("--builder must be"),
            std::string::npos);
}

/// The value after "key: " on its own line of `text`, or empty.
std::string info_value(const std::string& text, const std::string& key) {
  for (const std::string& line : lines_of(text))
    if (line.rfind(key + ": ", 0) == 0) return line.substr(key.size() + 2);
  return {};
}

/// "[x y z] - [x y z]" as two points.
bool parse_bounds(const std::string& text, double lo[3], double hi[3]) {
  char a, b, dash, c, d;
  std::istringstream s(text);
  return static_cast<bool>(s >> a >> lo[0] >> lo[1] >> lo[2] >> b >> dash >> c >> hi[0] >> hi[1] >>
                           hi[2] >> d) &&
         a == '[' && b == ']' && dash == '-' && c == '[' && d == ']';
}

/// A mesh written by the test: random vertices in a box it knows, polygons of 3 to 7 vertices
/// (fan-triangulated by the reader: k - 2 triangles each), as OFF.
struct WrittenMesh {
  std::string text;
  std::size_t vertices = 0, triangles = 0;
  double lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
};

WrittenMesh random_polygon_mesh(unsigned seed, const double centre[3], double size) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-0.5, 0.5);
  WrittenMesh m;
  m.vertices = 300 + rng() % 200;
  std::vector<std::string> faces;
  std::ostringstream v;
  v.precision(17);
  for (std::size_t i = 0; i < m.vertices; ++i) {
    double p[3];
    for (int a = 0; a < 3; ++a) {
      // Each axis its own extent, so that a swapped or repeated axis shows.
      p[a] = centre[a] + size * (0.2 + 0.4 * a) * u(rng);
      m.lo[a] = std::min(m.lo[a], p[a]);
      m.hi[a] = std::max(m.hi[a], p[a]);
    }
    v << p[0] << " " << p[1] << " " << p[2] << "\n";
  }
  const std::size_t polygons = 150 + rng() % 100;
  std::ostringstream f;
  for (std::size_t i = 0; i < polygons; ++i) {
    const std::size_t k = 3 + rng() % 5;
    m.triangles += k - 2;
    f << k;
    for (std::size_t j = 0; j < k; ++j)
      f << " " << rng() % m.vertices;
    f << "\n";
  }
  m.text = "OFF\n" + std::to_string(m.vertices) + " " + std::to_string(polygons) + " 0\n" +
           v.str() + f.str();
  return m;
}

TEST(CliInfo, ReportsCountsBoundsAndBothBuilders) {
  const ScratchDir dir;
  // Near the world origin, and in UTM-like coordinates (stored from an origin of its own).
  const double near[3] = {0.3, -2, 1}, far[3] = {500123, 4000456, 130};
  for (const auto& [centre, size, seed] : std::vector<std::tuple<const double*, double, unsigned>>{
           {near, 4.0, 5u}, {far, 150.0, 6u}}) {
    const WrittenMesh m = random_polygon_mesh(seed, centre, size);
    const std::string path = dir.write("mesh" + std::to_string(seed) + ".off", m.text);
    const CliResult r = run_cli("info --mesh '" + path + "'");
    ASSERT_EQ(r.status, 0) << r.err;
    SCOPED_TRACE(r.out);
    EXPECT_EQ(info_value(r.out, "mesh"), path);
    EXPECT_EQ(info_value(r.out, "vertices"), std::to_string(m.vertices));
    EXPECT_EQ(info_value(r.out, "triangles"), std::to_string(m.triangles));
    EXPECT_EQ(info_value(r.out, "non-finite vertices"), "0");
    double lo[3], hi[3];
    ASSERT_TRUE(parse_bounds(info_value(r.out, "bounds"), lo, hi));
    for (int a = 0; a < 3; ++a) {
      // Printed with 12 significant digits; the mesh keeps floats relative to its origin.
      const double tol = 1e-6 * size + 1e-11 * std::abs(centre[a]);
      EXPECT_NEAR(lo[a], m.lo[a], tol) << "axis " << a;
      EXPECT_NEAR(hi[a], m.hi[a], tol) << "axis " << a;
    }
    // README, "Georeferenced scans": the origin is (0, 0, 0) near the world origin, else the
    // bounding box's centre rounded to a power of ten below its size: 150 units around
    // (500123, 4000456, 130) are stored from (500100, 4000500, 100).
    EXPECT_EQ(info_value(r.out, "origin"), seed == 5u ? "0 0 0" : "500100 4000500 100");
    // Both builders, each a binary tree over every triangle: 2 leaves - 1 nodes, and the leaves
    // hold at least every triangle.
    for (const std::string builder : {"sah   ", "median"}) {
      const std::string stats = info_value(r.out, "bvh " + builder);
      ASSERT_FALSE(stats.empty()) << builder;
      std::size_t nodes = 0, leaves = 0, depth = 0, max_leaf = 0;
      ASSERT_EQ(
          std::sscanf(stats.c_str(), "build %*f ms, %zu nodes, %zu leaves, depth %zu, max leaf %zu",
                      &nodes, &leaves, &depth, &max_leaf),
          4)
          << stats;
      EXPECT_EQ(nodes, 2 * leaves - 1) << builder;
      EXPECT_GE(leaves * max_leaf, m.triangles) << builder;
      EXPECT_GE(depth, 1u) << builder;
      EXPECT_LE(depth, leaves) << builder;
    }
  }
}

TEST(CliInfo, NanVerticesAreReportedWithACount) {
  const ScratchDir dir;
  // 7 vertices, 3 of them NaN; of 6 triangles, 4 use one of those.
  const std::string mesh = dir.write("nan.off",
                                     "OFF\n7 6 0\n0 0 0\n1 0 0\n0 1 0\nnan 0 0\n1 1 0\n"
                                     "0 nan 0\n0 0 nan\n3 0 1 2\n3 0 1 3\n3 1 4 2\n3 3 5 6\n"
                                     "3 2 5 4\n3 6 1 2\n");
  const CliResult r = run_cli("info --mesh '" + mesh + "'");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("warning: 3 vertices with NaN or infinite coordinates rejected (4 "
                       "triangles"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(info_value(r.out, "non-finite vertices"), "3") << r.out;
  EXPECT_EQ(info_value(r.out, "triangles"), "6") << r.out;
  // The bounds are those of the finite vertices.
  double lo[3], hi[3];
  ASSERT_TRUE(parse_bounds(info_value(r.out, "bounds"), lo, hi)) << r.out;
  for (int a = 0; a < 3; ++a) {
    EXPECT_EQ(lo[a], 0) << a;
    EXPECT_EQ(hi[a], a < 2 ? 1 : 0) << a;
  }
}

// Every file of CGAL's collection either loads or is refused with status 2; nothing crashes.
TEST(CliInfo, NothingInTheCgalCollectionCrashes) {
  int loaded = 0, refused = 0;
  for (const auto& entry : std::filesystem::directory_iterator(SKETCH_CGAL_MESH_DIR)) {
    const std::string ext = entry.path().extension().string();
    if (ext != ".off" && ext != ".ply" && ext != ".obj" && ext != ".stl") continue;
    const CliResult r = run_cli("info --mesh '" + entry.path().string() + "'");
    ASSERT_TRUE(r.status == 0 || r.status == 2) << entry.path() << " status " << r.status << "\n"
                                                << r.err;
    if (r.status == 0)
      ++loaded;
    else
      ++refused;
    if (r.status == 2) EXPECT_NE(r.err.find(entry.path().string()), std::string::npos) << r.err;
  }
  std::printf("CGAL collection: %d loaded, %d refused with a message\n", loaded, refused);
  EXPECT_GT(loaded, 100);
}

}  // namespace
}  // namespace sketch::testing
