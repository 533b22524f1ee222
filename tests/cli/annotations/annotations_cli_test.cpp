// SPDX-License-Identifier: GPL-3.0-or-later
// Closing strokes, measuring and cutting regions from the command line.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <sstream>
#include <vector>

#include "cli_runner.h"
#include "sketch/document/document.h"
#include "sketch/editing/knot_editing.h"
#include "sketch/mesh/off_file.h"
#include "sketch/mesh/ply_file.h"
#include "sketch/strokes/scene.h"

namespace sketch::testing {
namespace {

using Json = nlohmann::json;
const std::string kData = SKETCH_DOCUMENTS_DATA;

std::string shell_word(const std::filesystem::path& p) {
  return "'" + p.string() + "'";
}

/// Projects the loop stroke onto the sphere into `doc` with the extra options.
CliResult project_loop(const std::filesystem::path& doc, const std::string& options = "") {
  return run_cli("project --mesh " + shell_word(kData + "/sphere.off") + " --camera " +
                 shell_word(kData + "/camera.json") + " --stroke " +
                 shell_word(kData + "/loop_stroke.csv") + " --label rim " + options + " --out " +
                 shell_word(doc));
}

std::vector<std::vector<std::string>> csv_rows(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> cells;
    std::string cell;
    bool quoted_cell = false;
    for (char c : line) {
      if (c == '"') quoted_cell = !quoted_cell;
      if (c == ',' && !quoted_cell) {
        cells.push_back(cell);
        cell.clear();
      } else {
        cell += c;
      }
    }
    cells.push_back(cell);
    rows.push_back(cells);
  }
  return rows;
}

/// The numbers of the ASCII DataArray named `name` in a VTP file.
std::vector<double> vtp_array(const std::string& text, const std::string& name) {
  const auto at = text.find("Name=\"" + name + "\"");
  if (at == std::string::npos) return {};
  const auto begin = text.find('>', at) + 1;
  const auto end = text.find("</DataArray>", begin);
  std::istringstream in(text.substr(begin, end - begin));
  std::vector<double> out;
  for (double v; in >> v;)
    out.push_back(v);
  return out;
}

/// The Float64 points of a VTP file (the first DataArray after <Points>).
std::vector<double> vtp_points(const std::string& text) {
  const auto at = text.find("<Points>");
  const auto begin = text.find('>', text.find("<DataArray", at)) + 1;
  std::istringstream in(text.substr(begin, text.find("</DataArray>", begin) - begin));
  std::vector<double> out;
  for (double v; in >> v;)
    out.push_back(v);
  return out;
}

double triangle_area(const std::vector<double>& p, std::size_t a, std::size_t b, std::size_t c) {
  const double u[3] = {p[3 * b] - p[3 * a], p[3 * b + 1] - p[3 * a + 1],
                       p[3 * b + 2] - p[3 * a + 2]};
  const double v[3] = {p[3 * c] - p[3 * a], p[3 * c + 1] - p[3 * a + 1],
                       p[3 * c + 2] - p[3 * a + 2]};
  const double n[3] = {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2],
                       u[0] * v[1] - u[1] * v[0]};
  return 0.5 * std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
}

double mesh_area(const TriangleMesh& m) {
  double area = 0;
  for (const auto& t : m.triangles) {
    const Vec3d a = m.world_position(t[0]), b = m.world_position(t[1]), c = m.world_position(t[2]);
    area += 0.5 * length(cross(b - a, c - a));
  }
  return area;
}

/// The area of the unit sphere seen inside the closed pen path, from the camera of camera.json
/// (perspective, at (0, 0, 5), 30 degrees, 400 x 300): integrated over the sphere itself, an
/// independent reckoning of what the region cut out of the tessellated sphere should measure.
double sphere_area_inside_stroke() {
  std::vector<std::pair<double, double>> polygon;
  std::istringstream in(read_text(kData + "/loop_stroke.csv"));
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line)) {
    double x, y;
    char comma;
    std::istringstream l(line);
    l >> x >> comma >> y;
    polygon.emplace_back(x, y);
  }
  const double t = std::tan(15 * std::numbers::pi / 180);
  auto inside = [&](double px, double py) {
    bool in = false;
    for (std::size_t i = 0, j = polygon.size() - 1; i < polygon.size(); j = i++) {
      const auto [xi, yi] = polygon[i];
      const auto [xj, yj] = polygon[j];
      if ((yi > py) != (yj > py) && px < (xj - xi) * (py - yi) / (yj - yi) + xi) in = !in;
    }
    return in;
  };
  const int n_theta = 900, n_phi = 1800;
  const double theta_max = 0.8, d_theta = theta_max / n_theta, d_phi = 2 * std::numbers::pi / n_phi;
  double area = 0;
  for (int i = 0; i < n_theta; ++i) {
    const double theta = (i + 0.5) * d_theta;
    for (int k = 0; k < n_phi; ++k) {
      const double phi = (k + 0.5) * d_phi;
      const double X = std::sin(theta) * std::cos(phi), Y = std::sin(theta) * std::sin(phi),
                   Z = std::cos(theta);
      const double x = 200 + X / (5 - Z) / (t * 400.0 / 300.0) * 200;
      const double y = 150 + Y / (5 - Z) / t * 150;
      if (Z > 0.2 && inside(x, y)) area += std::sin(theta) * d_theta * d_phi;
    }
  }
  return area;
}

TEST(CliClosing, AStrokeWhoseEndsMeetCloses) {
  ScratchDir dir;
  const CliResult r = project_loop(dir.file("loop.sketch.json"));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find(", closed"), std::string::npos) << r.err;
  const Json doc = Json::parse(read_text(dir.file("loop.sketch.json")));
  EXPECT_EQ(doc["version"], 2);
  const Json& stroke = doc["annotations"][0];
  EXPECT_EQ(stroke["id"], 1);
  EXPECT_EQ(stroke["kind"], "stroke");
  EXPECT_EQ(stroke["closed"], true);
  EXPECT_EQ(stroke["paths"][0]["closed"], true);
  EXPECT_EQ(stroke["settings"]["close_px"], 6);
  // The ends are about 4 px apart: 3 px is too little to close.
  const CliResult open = project_loop(dir.file("open.sketch.json"), "--close-px 3");
  ASSERT_EQ(open.status, 0) << open.err;
  EXPECT_EQ(open.err.find(", closed"), std::string::npos) << open.err;
  EXPECT_EQ(Json::parse(read_text(dir.file("open.sketch.json")))["annotations"][0]["closed"],
            false);
  const CliResult bad = project_loop(dir.file("bad.sketch.json"), "--close-px -1");
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.err.find("--close-px must not be negative"), std::string::npos) << bad.err;
}

TEST(CliMeasure, ClosedCurveOnTheScanHasAreaAndPerimeter) {
  ScratchDir dir;
  ASSERT_EQ(project_loop(dir.file("loop.sketch.json")).status, 0);
  const CliResult r = run_cli("measure " + shell_word(dir.file("loop.sketch.json")) + " --csv " +
                              shell_word(dir.file("m.csv")));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("1 annotations (unit: mm)"), std::string::npos) << r.err;
  const auto rows = csv_rows(read_text(dir.file("m.csv")));
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0],
            (std::vector<std::string>{"id", "kind", "label", "category", "length", "surface_length",
                                      "chord", "area", "perimeter", "angle", "points"}));
  const auto& row = rows[1];
  ASSERT_EQ(row.size(), 11u);
  EXPECT_EQ(row[0], "1");
  EXPECT_EQ(row[1], "closed");
  EXPECT_EQ(row[2], "\"rim\"");
  const double area = std::stod(row[7]), perimeter = std::stod(row[8]);
  // The smaller side, the patch facing the camera: as the sphere itself has it, within the
  // tessellation's error (the mesh's area is 0.4% below the sphere's) and the integration's.
  const double expected = sphere_area_inside_stroke();
  EXPECT_NEAR(area, expected, 0.01 * expected);
  EXPECT_DOUBLE_EQ(perimeter, std::stod(row[4]));
  // Without the meshes there is no area, and stderr says why.
  const CliResult bare =
      run_cli("measure " + shell_word(dir.file("loop.sketch.json")) + " --no-meshes");
  ASSERT_EQ(bare.status, 0) << bare.err;
  EXPECT_EQ(csv_rows(bare.out)[1][7], "");
  EXPECT_NE(bare.err.find("annotation 1: no meshes loaded"), std::string::npos) << bare.err;
}

TEST(CliRegion, TheCutMeshCarriesRegionAndSourceTriangle) {
  ScratchDir dir;
  ASSERT_EQ(project_loop(dir.file("loop.sketch.json")).status, 0);
  const CliResult m = run_cli("measure " + shell_word(dir.file("loop.sketch.json")));
  ASSERT_EQ(m.status, 0) << m.err;
  const double area = std::stod(csv_rows(m.out)[1][7]);
  const CliResult r = run_cli("region " + shell_word(dir.file("loop.sketch.json")) + " --out " +
                              shell_word(dir.file("cut.vtp")));
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string vtp = read_text(dir.file("cut.vtp"));
  const auto region = vtp_array(vtp, "region"), source = vtp_array(vtp, "source_triangle");
  const auto connectivity = vtp_array(vtp, "connectivity");
  const auto points = vtp_points(vtp);
  const TriangleMesh sphere = read_off_file(kData + "/sphere.off");
  ASSERT_EQ(region.size(), source.size());
  ASSERT_EQ(connectivity.size(), 3 * region.size());
  EXPECT_GT(region.size(), sphere.triangle_count());  // the crossed triangles are split
  double inside = 0, total = 0;
  for (std::size_t f = 0; f < region.size(); ++f) {
    EXPECT_TRUE(region[f] == 0 || region[f] == 1) << f;
    EXPECT_GE(source[f], 0);
    EXPECT_LT(source[f], static_cast<double>(sphere.triangle_count()));
    const double a = triangle_area(points, static_cast<std::size_t>(connectivity[3 * f]),
                                   static_cast<std::size_t>(connectivity[3 * f + 1]),
                                   static_cast<std::size_t>(connectivity[3 * f + 2]));
    total += a;
    if (region[f] == 1) inside += a;
  }
  EXPECT_NEAR(inside, area, 1e-9 * area);
  EXPECT_NEAR(total, mesh_area(sphere), 1e-12 * total);
  // The region alone, as PLY, reads back as a mesh with just the inside faces.
  const CliResult ply = run_cli("region " + shell_word(dir.file("loop.sketch.json")) +
                                " --inside-only --out " + shell_word(dir.file("inside.ply")));
  ASSERT_EQ(ply.status, 0) << ply.err;
  const TriangleMesh alone = read_ply_file(dir.file("inside.ply").string());
  std::size_t inside_faces = 0;
  for (double v : region)
    inside_faces += v == 1;
  EXPECT_EQ(alone.triangle_count(), inside_faces);
  EXPECT_NEAR(mesh_area(alone), area, 1e-6 * area);  // PLY positions are read as floats
}

/// The loop stroke shrunk to 40% about its centre (200, 150): a loop well inside the first.
std::filesystem::path inner_loop_stroke(const ScratchDir& dir) {
  std::istringstream in(read_text(kData + "/loop_stroke.csv"));
  std::ofstream out(dir.file("inner.csv"));
  std::string line;
  std::getline(in, line);
  out << line << "\n";
  while (std::getline(in, line)) {
    double x, y, pressure, time;
    char comma;
    std::istringstream l(line);
    l >> x >> comma >> y >> comma >> pressure >> comma >> time;
    out << 200 + 0.4 * (x - 200) << "," << 150 + 0.4 * (y - 150) << "," << pressure << "," << time
        << "\n";
  }
  return dir.file("inner.csv");
}

/// `into` with the annotations of `from` added, renumbered from next_id.
void add_annotations(const std::filesystem::path& into, const std::filesystem::path& from) {
  Json a = Json::parse(read_text(into)), b = Json::parse(read_text(from));
  int next = a["next_id"];
  for (Json item : b["annotations"]) {
    item["id"] = next++;
    a["annotations"].push_back(item);
  }
  a["next_id"] = next;
  std::ofstream(into) << a.dump();
}

TEST(CliRegion, EveryRegionInOneCutMesh) {
  ScratchDir dir;
  const std::filesystem::path doc = dir.file("two.sketch.json");
  ASSERT_EQ(project_loop(doc).status, 0);
  const CliResult inner = run_cli("project --mesh " + shell_word(kData + "/sphere.off") +
                                  " --camera " + shell_word(kData + "/camera.json") + " --stroke " +
                                  shell_word(inner_loop_stroke(dir)) + " --out " +
                                  shell_word(dir.file("in.sketch.json")));
  ASSERT_EQ(inner.status, 0) << inner.err;
  add_annotations(doc, dir.file("in.sketch.json"));
  const CliResult m = run_cli("measure " + shell_word(doc));
  ASSERT_EQ(m.status, 0) << m.err;
  const auto rows = csv_rows(m.out);
  ASSERT_EQ(rows.size(), 3u);
  const double outer_area = std::stod(rows[1][7]), inner_area = std::stod(rows[2][7]);
  ASSERT_LT(inner_area, 0.3 * outer_area);

  const CliResult r =
      run_cli("region " + shell_word(doc) + " --out " + shell_word(dir.file("all.vtp")));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("region: 2 regions"), std::string::npos) << r.err;
  const std::string vtp = read_text(dir.file("all.vtp"));
  const auto region = vtp_array(vtp, "region"), connectivity = vtp_array(vtp, "connectivity");
  const auto points = vtp_points(vtp);
  std::map<int, double> area;
  for (std::size_t f = 0; f < region.size(); ++f)
    area[static_cast<int>(region[f])] +=
        triangle_area(points, static_cast<std::size_t>(connectivity[3 * f]),
                      static_cast<std::size_t>(connectivity[3 * f + 1]),
                      static_cast<std::size_t>(connectivity[3 * f + 2]));
  ASSERT_EQ(area.size(), 3u);  // outside, the ring of annotation 1, the inner patch 2
  EXPECT_NEAR(area[2], inner_area, 1e-9 * inner_area);
  EXPECT_NEAR(area[1], outer_area - inner_area, 1e-9 * outer_area);
  const double total = mesh_area(read_off_file(kData + "/sphere.off"));
  EXPECT_NEAR(area[0] + area[1] + area[2], total, 1e-12 * total);

  // The same loop twice: their cuts meet in every triangle, so they go one at a time.
  add_annotations(doc, doc);
  const CliResult twice =
      run_cli("region " + shell_word(doc) + " --out " + shell_word(dir.file("x.vtp")));
  EXPECT_EQ(twice.status, 1);
  EXPECT_NE(twice.err.find("both cut triangle"), std::string::npos) << twice.err;
  EXPECT_FALSE(std::filesystem::exists(dir.file("x.vtp")));
  const CliResult one =
      run_cli("region " + shell_word(doc) + " --id 2 --out " + shell_word(dir.file("x.vtp")));
  EXPECT_EQ(one.status, 0) << one.err;
}

TEST(CliEdit, AKnotMovesOnTheSurfaceAndTheLoopStillBoundsItsRegion) {
  ScratchDir dir;
  const std::filesystem::path doc = dir.file("loop.sketch.json");
  ASSERT_EQ(project_loop(doc).status, 0);
  const std::string original = read_text(doc);
  const Document before = load_document(doc.string());
  ASSERT_EQ(before.strokes.size(), 1u);
  ASSERT_TRUE(before.strokes[0].closed);
  const std::vector<Knot> knots_before = knots(before.strokes[0]);
  ASSERT_GE(knots_before.size(), 4u);
  // Knot 0 of a closed loop (the closing segment ends there too), pulled outwards a little.
  const Vec3d aim = knots_before[0].position * 1.05 + Vec3d{0.03, 0, 0};
  const CliResult r =
      run_cli("edit " + shell_word(doc) + " --curve 1 --move-point 0 --to '" +
              std::to_string(aim.x) + " " + std::to_string(aim.y) + " " + std::to_string(aim.z) +
              "' --out " + shell_word(dir.file("edited.sketch.json")));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("moved knot 0 of annotation 1"), std::string::npos) << r.out;
  EXPECT_EQ(read_text(doc), original);  // DOC is not written
  const Document after = load_document(dir.file("edited.sketch.json").string());
  const DrawnStroke& s = after.strokes.at(0);
  EXPECT_TRUE(s.edited);
  EXPECT_EQ(after.file_version(), 2);
  const std::vector<Knot> knots_after = knots(s);
  ASSERT_EQ(knots_after.size(), knots_before.size());
  for (std::size_t i = 1; i < knots_after.size(); ++i)
    EXPECT_EQ(knots_after[i].position, knots_before[i].position) << "knot " << i;
  EXPECT_EQ(s.curve.segments.back().curve.p[3], knots_after[0].position);  // still closed
  Scene scene;
  scene.add_mesh(std::make_shared<TriangleMesh>(read_off_file(kData + "/sphere.off")));
  const double diagonal = 2 * std::sqrt(3.0);
  EXPECT_LT(scene.snap(knots_after[0].position)->residual, 1e-6);
  EXPECT_LT(length(knots_after[0].position - knots_before[0].position), 0.2);
  EXPECT_GT(length(knots_after[0].position - knots_before[0].position), 0.01);
  ASSERT_TRUE(s.paths.at(0).closed);
  for (const SurfaceHit& h : s.paths[0].points)
    EXPECT_LE(scene.snap(h.point)->residual, 1e-5 * diagonal);
  // The loop still bounds a region, measured on the edited path.
  const CliResult m = run_cli("measure " + shell_word(dir.file("edited.sketch.json")));
  ASSERT_EQ(m.status, 0) << m.err;
  EXPECT_FALSE(csv_rows(m.out)[1][7].empty()) << m.out;
  // Bad edits: a knot that does not exist, a curve that is not there, a bad number.
  const std::string base = "edit " + shell_word(doc) + " --out " + shell_word(dir.file("x.json"));
  const std::pair<std::string, std::string> bad[] = {
      {" --curve 1 --move-point 999 --to '0 0 1'", "knots (0 to"},
      {" --curve 7 --move-point 0 --to '0 0 1'", "annotation 7 is not a drawn curve"},
      {" --curve 1 --move-point 1.5 --to '0 0 1'", "a knot number"},
      {" --curve 1 --move-point 0 --to '0 0'", "--to"},
  };
  for (const auto& [options, message] : bad) {
    const CliResult e = run_cli(base + options);
    EXPECT_EQ(e.status, 2) << options;
    EXPECT_NE(e.err.find(message), std::string::npos) << e.err;
  }
  EXPECT_FALSE(std::filesystem::exists(dir.file("x.json")));
}

TEST(CliRegion, ClearErrors) {
  ScratchDir dir;
  ASSERT_EQ(project_loop(dir.file("open.sketch.json"), "--close-px 0").status, 0);
  const std::string doc = shell_word(dir.file("open.sketch.json"));
  struct Case {
    std::string args, message;
  };
  const Case cases[] = {
      {"region " + doc + " --out " + shell_word(dir.file("x.vtp")),
       "has no closed curve on a mesh"},
      {"region " + doc + " --id 9 --out " + shell_word(dir.file("x.vtp")),
       "annotation 9 is not a closed curve"},
      {"region " + doc + " --out " + shell_word(dir.file("x.stl")), "name it .vtp, .ply or .obj"},
      {"measure " + doc + " --mesh a.off --mesh b.off", "give one --mesh for each"},
      {"measure", "measure needs one document"},
  };
  for (const Case& c : cases) {
    const CliResult r = run_cli(c.args);
    EXPECT_EQ(r.status, 2) << c.args;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir.file("x.vtp")));
  }
}

TEST(CliMeasure, AVersion1DocumentIsMeasuredOnItsMesh) {
  ScratchDir dir;
  std::filesystem::copy(kData + "/version1_loop.sketch.json", dir.file("old.sketch.json"));
  std::filesystem::copy(kData + "/sphere.off", dir.file("sphere.off"));
  const CliResult r = run_cli("measure " + shell_word(dir.file("old.sketch.json")));
  ASSERT_EQ(r.status, 0) << r.err;
  const auto rows = csv_rows(r.out);
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[1][1], "curve");  // version 1 had no closed strokes
  EXPECT_GT(std::stod(rows[1][4]), 2.0);
  // The geodesic between the curve's ends: no shorter than the chord, no longer than the curve
  // itself (a path along the surface between the same ends).
  ASSERT_FALSE(rows[1][5].empty()) << r.err;
  const double along = std::stod(rows[1][5]), chord = std::stod(rows[1][6]);
  EXPECT_GE(along, chord * (1 - 1e-12));
  EXPECT_LE(along, std::stod(rows[1][4]));
  // Measuring changes nothing: the file is still version 1.
  EXPECT_EQ(read_text(dir.file("old.sketch.json")),
            read_text(kData + "/version1_loop.sketch.json"));
}

TEST(CliMeasure, ALineOnTheScanHasItsGeodesicBesideTheChord) {
  ScratchDir dir;
  std::filesystem::copy(kData + "/sphere.off", dir.file("sphere.off"));
  Scene scene;
  scene.add_mesh(std::make_shared<const TriangleMesh>(read_off_file(kData + "/sphere.off")));
  const auto a = scene.snap({0.6, 0, 0.8}), b = scene.snap({0, 0.6, 0.8});
  ASSERT_TRUE(a && b);
  const auto point = [](const SurfaceHit& h) {
    return Json{{"name", ""},
                {"point", {h.point.x, h.point.y, h.point.z}},
                {"attachment", {0, h.triangle, h.b1, h.b2}},
                {"normal", {h.normal.x, h.normal.y, h.normal.z}}};
  };
  const Json doc = {{"format", "sketch3d"},
                    {"version", 2},
                    {"unit", "mm"},
                    {"next_id", 2},
                    {"meshes", {{{"path", "sphere.off"}}}},
                    {"planes", Json::array()},
                    {"annotations",
                     {{{"id", 1},
                       {"kind", "line"},
                       {"label", "span"},
                       {"points", {point(a->hit), point(b->hit)}}}}}};
  std::ofstream(dir.file("line.sketch.json")) << doc.dump();
  const CliResult r = run_cli("measure " + shell_word(dir.file("line.sketch.json")));
  ASSERT_EQ(r.status, 0) << r.err;
  const auto rows = csv_rows(r.out);
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[1][1], "line");
  const double chord = std::stod(rows[1][6]), along = std::stod(rows[1][5]);
  EXPECT_DOUBLE_EQ(chord, length(b->hit.point - a->hit.point));
  // The sphere's arc between the two, less the tessellation's shortfall (the polyhedron lies
  // inside the sphere; its geodesics are up to about 1% shorter at this size).
  const double arc = std::acos(dot(normalize(a->hit.point), normalize(b->hit.point)));
  EXPECT_GT(along, chord);
  EXPECT_NEAR(along, arc, 0.015 * arc);
  // The same number as `sketch3d-cli geodesic` between the same points.
  const auto word = [](const Vec3d& p) {
    std::ostringstream s;
    s.precision(17);
    s << "'" << p.x << " " << p.y << " " << p.z << "'";
    return s.str();
  };
  const CliResult g = run_cli("geodesic --mesh " + shell_word(dir.file("sphere.off")) + " --from " +
                              word(a->hit.point) + " --to " + word(b->hit.point));
  ASSERT_EQ(g.status, 0) << g.err;
  const std::string last = g.out.substr(g.out.rfind("length "));
  EXPECT_NEAR(std::stod(last.substr(7)), along, 1e-9 * along);
}

}  // namespace
}  // namespace sketch::testing
