// SPDX-License-Identifier: GPL-3.0-or-later
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>
#include <vector>

#include <nlohmann/json.hpp>

#include "../../unit/strokes/curve_reference.h"
#include "cli_runner.h"
#include "sketch/document/document.h"

namespace sketch::testing {
namespace {

// A 1 x 1 square at z = 0.5 (two triangles) and the camera 5 above the origin looking down.
const char* kSquareOff =
    "OFF\n4 1 0\n-0.5 -0.5 0.5\n0.5 -0.5 0.5\n0.5 0.5 0.5\n-0.5 0.5 0.5\n"
    "4 0 1 2 3\n";
const char* kCamera = R"({"position": [0, 0, 5], "focal_point": [0, 0, 0], "view_up": [0, 1, 0],
  "view_angle": 30.0, "parallel_projection": false, "parallel_scale": 1.0, "viewport": [400, 300]})";

std::string stroke_csv(int n) {
  std::ostringstream s;
  s << "x,y,pressure,time\n";
  for (int i = 0; i < n; ++i)
    s << 20 + 360.0 * i / (n - 1) << "," << 150 + 30 * std::sin(i * 0.05) << ","
      << 0.5 + 0.4 * std::sin(i * 0.02) << "," << 0.001 * i << "\n";
  return s.str();
}

std::vector<std::vector<std::string>> csv_rows(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> cells;
    std::string cell;
    std::istringstream l(line);
    while (std::getline(l, cell, ','))
      cells.push_back(cell);
    if (!line.empty() && line.back() == ',') cells.push_back("");
    rows.push_back(cells);
  }
  return rows;
}

/// The numbers of the ASCII DataArray named `name` in a VTP file written as text.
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

// The contract's perspective ray for the camera above, and where it meets z = h.
void expected_point(double x, double y, double h, double out[3]) {
  const double nx = 2 * x / 400 - 1, ny = 2 * y / 300 - 1;
  const double t = std::tan(15 * std::numbers::pi / 180);
  // w = (0,0,-1), u = w x up = (1,0,0), v = u x w = (0,1,0).
  double d[3] = {nx * t * 400.0 / 300.0, ny * t, -1};
  const double len = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
  for (double& c : d)
    c /= len;
  const double s = (h - 5) / d[2];
  out[0] = s * d[0];
  out[1] = s * d[1];
  out[2] = 5 + s * d[2];
}

struct Inputs {
  ScratchDir dir;
  std::string mesh = dir.write("square.off", kSquareOff);
  std::string camera = dir.write("camera.json", kCamera);
  std::string stroke = dir.write("stroke.csv", stroke_csv(200));
  std::string project(const std::string& out, const std::string& extra = "") const {
    return "project --mesh '" + mesh + "' --plane '0 0 0 0 0 1' --camera '" + camera +
           "' --stroke '" + stroke + "' --out '" + out + "' " + extra;
  }
};

TEST(CliProject, CsvRowsAreExactHitsNumberedMeshesThenPlanes) {
  const Inputs in;
  const std::string out = in.dir.file("hits.csv").string();
  const CliResult r = run_cli(in.project(out, "--placement meshes-then-plane"));
  ASSERT_EQ(r.status, 0) << r.err;
  const auto rows = csv_rows(read_text(out));
  ASSERT_EQ(rows.size(), 201u);
  EXPECT_EQ(rows[0], (std::vector<std::string>{"index", "hit", "x", "y", "z", "surface", "triangle",
                                               "b1", "b2"}));
  std::istringstream samples(stroke_csv(200));
  std::string line;
  std::getline(samples, line);
  int on_mesh = 0, on_plane = 0;
  for (int i = 0; i < 200; ++i) {
    std::getline(samples, line);
    double x, y;
    char comma;
    std::istringstream(line) >> x >> comma >> y;
    const auto& row = rows[i + 1];
    ASSERT_EQ(row.size(), 9u) << i;
    EXPECT_EQ(row[0], std::to_string(i));
    ASSERT_EQ(row[1], "1") << i;
    const int surface = std::stoi(row[5]);
    double e[3];
    expected_point(x, y, surface == 0 ? 0.5 : 0.0, e);
    for (int a = 0; a < 3; ++a)
      EXPECT_NEAR(std::stod(row[2 + a]), e[a], 1e-6) << i;
    if (surface == 0) {
      ++on_mesh;
      EXPECT_TRUE(row[6] == "0" || row[6] == "1");
      EXPECT_FALSE(row[7].empty());
    } else {
      ++on_plane;
      EXPECT_EQ(surface, 1);
      EXPECT_EQ(row[6], "-1");
      EXPECT_TRUE(row[7].empty() && row[8].empty());
    }
  }
  EXPECT_GT(on_mesh, 20);
  EXPECT_GT(on_plane, 20);

  // Onto meshes only: the rows off the square are misses with empty cells.
  const CliResult m = run_cli(in.project(out, "--placement meshes"));
  ASSERT_EQ(m.status, 0) << m.err;
  const auto mrows = csv_rows(read_text(out));
  EXPECT_EQ(mrows[1], (std::vector<std::string>{"0", "0", "", "", "", "", "", "", ""}));
}

TEST(CliProject, DocumentThenFitThenExportEveryFormat) {
  const Inputs in;
  const std::string doc = in.dir.file("a.sketch.json").string();
  const CliResult r = run_cli(in.project(doc, "--placement meshes-then-plane --label ridge"));
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string text = read_text(doc);
  EXPECT_NE(text.find("\"format\": \"sketch3d\""), std::string::npos);
  EXPECT_NE(text.find("\"path\": \"square.off\""), std::string::npos);
  EXPECT_NE(text.find("\"label\": \"ridge\""), std::string::npos);
  EXPECT_NE(text.find("fnv1a64:"), std::string::npos);

  const std::string fine = in.dir.file("fine.sketch.json").string();
  const CliResult f = run_cli("fit '" + doc + "' --tolerance-px 0.05 --out '" + fine + "'");
  ASSERT_EQ(f.status, 0) << f.err;
  auto segments = [](const std::string& err) {
    const auto p = err.find("strokes, ");
    return std::stoi(err.substr(p + 9));
  };
  const CliResult same =
      run_cli("fit '" + doc + "' --out '" + in.dir.file("b.sketch.json").string() + "'");
  ASSERT_EQ(same.status, 0) << same.err;
  EXPECT_GT(segments(f.err), segments(same.err));
  // Refitting with the same settings is deterministic: the document comes back identical.
  EXPECT_EQ(read_text(in.dir.file("b.sketch.json")), text);
  const CliResult re = run_cli("fit '" + doc + "' --reproject --out '" +
                               in.dir.file("c.sketch.json").string() + "'");
  ASSERT_EQ(re.status, 0) << re.err;
  EXPECT_EQ(read_text(in.dir.file("c.sketch.json")), text);

  for (const std::string format : {"vtp", "obj", "csv", "mrk.json"}) {
    const std::string out = in.dir.file("curve." + format).string();
    const CliResult e =
        run_cli("export '" + fine + "' --format " + format + " --out '" + out + "'");
    ASSERT_EQ(e.status, 0) << format << ": " << e.err;
  }
  // Each export holds the curves of the document it was made from: read back here and compared
  // with the document's Bézier segments evaluated by the test (curve_reference.h).
  const Document exported = load_document(fine);
  ASSERT_EQ(exported.strokes.size(), 1u);
  const DrawnStroke& stroke = exported.strokes[0];
  ASSERT_GT(stroke.curve.segments.size(), 1u);
  const auto pieces = reference_curve_points(stroke.curve);
  ASSERT_FALSE(pieces.empty());
  std::size_t expected_points = 0;
  for (const auto& piece : pieces)
    expected_points += piece.size();
  ASSERT_EQ(expected_points, reference_point_count(stroke.curve));
  {
    SCOPED_TRACE("csv");
    const auto rows = csv_rows(read_text(in.dir.file("curve.csv")));
    ASSERT_EQ(rows.size(), expected_points + 1);
    EXPECT_EQ(rows[0],
              (std::vector<std::string>{"stroke", "piece", "index", "x", "y", "z", "width",
                                        "pressure", "arc_length", "surface", "triangle", "label"}));
    std::size_t row = 1;
    for (std::size_t k = 0; k < pieces.size(); ++k)
      for (std::size_t i = 0; i < pieces[k].size(); ++i, ++row) {
        const auto& r = rows[row];
        ASSERT_EQ(r.size(), 12u) << row;
        EXPECT_EQ(r[0], "0");
        EXPECT_EQ(r[1], std::to_string(k));
        EXPECT_EQ(r[2], std::to_string(i));
        EXPECT_TRUE(
            same_point({std::stod(r[3]), std::stod(r[4]), std::stod(r[5])}, pieces[k][i].position))
            << row;
        EXPECT_NEAR(std::stod(r[6]), stroke.width * pieces[k][i].pressure, 1e-12) << row;
        EXPECT_EQ(r[11], "\"ridge\"");
      }
  }
  {
    SCOPED_TRACE("obj");
    std::vector<Vec3d> v;
    std::vector<std::vector<std::size_t>> lines;
    std::istringstream text(read_text(in.dir.file("curve.obj")));
    for (std::string line; std::getline(text, line);) {
      std::istringstream l(line);
      std::string tag;
      l >> tag;
      if (tag == "v") {
        Vec3d p;
        ASSERT_TRUE(l >> p.x >> p.y >> p.z) << line;
        v.push_back(p);
      } else if (tag == "l") {
        lines.emplace_back();
        for (std::size_t i; l >> i;)
          lines.back().push_back(i);
      } else if (tag == "o") {
        EXPECT_EQ(line, "o stroke_0_ridge");
      }
    }
    EXPECT_EQ(v.size(), expected_points);
    ASSERT_EQ(lines.size(), pieces.size());
    for (std::size_t k = 0; k < pieces.size(); ++k) {
      ASSERT_EQ(lines[k].size(), pieces[k].size());
      for (std::size_t i = 0; i < pieces[k].size(); ++i) {
        ASSERT_TRUE(lines[k][i] >= 1 && lines[k][i] <= v.size());
        EXPECT_TRUE(same_point(v[lines[k][i] - 1], pieces[k][i].position)) << k << " " << i;
      }
    }
  }
  {
    SCOPED_TRACE("vtp");
    const std::string text = read_text(in.dir.file("curve.vtp"));
    EXPECT_EQ(text.rfind("<?xml", 0), 0u);
    EXPECT_NE(text.find("NumberOfPoints=\"" + std::to_string(expected_points) + "\""),
              std::string::npos);
    EXPECT_NE(text.find("NumberOfLines=\"" + std::to_string(pieces.size()) + "\""),
              std::string::npos);
    const std::vector<double> xyz = vtp_array(text, "Points");
    const std::vector<double> connectivity = vtp_array(text, "connectivity");
    const std::vector<double> offsets = vtp_array(text, "offsets");
    ASSERT_EQ(xyz.size(), 3 * expected_points);
    ASSERT_EQ(connectivity.size(), expected_points);
    ASSERT_EQ(offsets.size(), pieces.size());
    std::size_t c = 0;
    for (std::size_t k = 0; k < pieces.size(); ++k) {
      EXPECT_EQ(offsets[k], double(c + pieces[k].size()));
      for (std::size_t i = 0; i < pieces[k].size(); ++i, ++c) {
        const auto id = static_cast<std::size_t>(connectivity[c]);
        ASSERT_LT(id, expected_points);
        EXPECT_TRUE(
            same_point({xyz[3 * id], xyz[3 * id + 1], xyz[3 * id + 2]}, pieces[k][i].position))
            << k << " " << i;
      }
    }
  }
  {
    SCOPED_TRACE("mrk.json");
    // Slicer gets the curve's truth on the surface: its bound polyline, point for point.
    const auto m = nlohmann::json::parse(read_text(in.dir.file("curve.mrk.json")));
    ASSERT_EQ(stroke.paths.size(), pieces.size());
    EXPECT_EQ(m["markups"].size(), pieces.size());
    for (std::size_t k = 0; k < pieces.size() && k < m["markups"].size(); ++k) {
      const auto& curve = m["markups"][k];
      EXPECT_EQ(curve["type"], "Curve");
      EXPECT_EQ(curve["coordinateSystem"], "LPS");
      const auto& points = curve["controlPoints"];
      const auto& path = stroke.paths[k].points;
      ASSERT_GT(path.size(), 1u);
      ASSERT_EQ(points.size(), path.size());
      for (std::size_t i = 0; i < path.size(); ++i) {
        const auto& p = points[i]["position"];
        EXPECT_TRUE(
            same_point({p[0].get<double>(), p[1].get<double>(), p[2].get<double>()}, path[i].point))
            << k << " " << i;
      }
    }
  }
  // The format from the file name.
  const CliResult byname =
      run_cli("export '" + fine + "' --out '" + in.dir.file("x.vtp").string() + "'");
  EXPECT_EQ(byname.status, 0) << byname.err;
  const CliResult vtp = run_cli(in.project(in.dir.file("direct.vtp").string()));
  ASSERT_EQ(vtp.status, 0) << vtp.err;
  EXPECT_NE(read_text(in.dir.file("direct.vtp")).find("<VTKFile type=\"PolyData\""),
            std::string::npos);
}

TEST(CliProject, BadInputExitsTwoWithAClearMessage) {
  const Inputs in;
  const std::string out = in.dir.file("o.csv").string();
  struct Case {
    std::string args, message;
  };
  const std::string bad_stroke = in.dir.write("bad.csv", "x,y,pressure,time\n1,2,3\n");
  const std::string bad_header = in.dir.write("header.csv", "x y\n1 2\n");
  const std::string bad_camera = in.dir.write("cam.json", R"({"position": [0,0,5]})");
  const std::vector<Case> cases = {
      {in.project(out, "--placement everywhere"), "placement must be"},
      {in.project(out, "--on-miss jump"), "on-miss must be"},
      {in.project(out, "--tolerance-px -1"), "--tolerance-px must be a positive number"},
      {in.project(in.dir.file("o.ply").string()), "--out must end in"},
      {"project --mesh '" + in.mesh + "' --camera '" + in.camera + "' --stroke '" + bad_stroke +
           "' --out '" + out + "'",
       "bad.csv:2: expected 4 values, found 3"},
      {"project --mesh '" + in.mesh + "' --camera '" + in.camera + "' --stroke '" + bad_header +
           "' --out '" + out + "'",
       "header.csv:1: the header must name columns x and y"},
      {"project --mesh '" + in.mesh + "' --camera '" + bad_camera + "' --stroke '" + in.stroke +
           "' --out '" + out + "'",
       "cam.json: missing \"focal_point\""},
      {"project --mesh '" + in.dir.file("none.off").string() + "' --camera '" + in.camera +
           "' --stroke '" + in.stroke + "' --out '" + out + "'",
       "none.off"},
      {"project --plane '0 0 0 0 0' --camera '" + in.camera + "' --stroke '" + in.stroke +
           "' --out '" + out + "'",
       "--plane needs six numbers"},
  };
  for (const Case& c : cases) {
    const CliResult r = run_cli(c.args);
    EXPECT_EQ(r.status, 2) << c.args << "\n" << r.err;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << r.err;
  }
}

TEST(CliFitExport, BadDocumentsExitTwoAndLoseNothing) {
  const Inputs in;
  const std::string doc = in.dir.file("a.sketch.json").string();
  ASSERT_EQ(run_cli(in.project(doc)).status, 0);
  const std::string good = read_text(doc);
  const std::string newer =
      in.dir.write("newer.sketch.json", R"({"format": "sketch3d", "version": 99, "strokes": []})");
  const std::string truncated = in.dir.write("cut.sketch.json", good.substr(0, good.size() / 2));
  for (const auto& [path, message] : std::vector<std::pair<std::string, std::string>>{
           {newer, "newer sketch3d (document version 99"},
           {truncated, "truncated"},
           {in.dir.file("missing.sketch.json").string(), "no such file"}}) {
    for (const std::string command : {"fit", "export"}) {
      const std::string out = in.dir.file("out.csv").string();
      const CliResult r = run_cli(command + " '" + path + "' --out '" + out + "'");
      EXPECT_EQ(r.status, 2) << command << " " << path;
      EXPECT_NE(r.err.find(path), std::string::npos) << r.err;
      EXPECT_NE(r.err.find(message), std::string::npos) << r.err;
    }
  }
  EXPECT_EQ(read_text(newer), R"({"format": "sketch3d", "version": 99, "strokes": []})");
  // A changed mesh warns; a missing one stops --reproject.
  std::ofstream(in.mesh, std::ios::app) << "\n";
  const CliResult warn =
      run_cli("fit '" + doc + "' --out '" + in.dir.file("b.sketch.json").string() + "'");
  EXPECT_EQ(warn.status, 0) << warn.err;
  EXPECT_NE(warn.err.find("changed since the document was saved"), std::string::npos) << warn.err;
  std::filesystem::remove(in.mesh);
  const CliResult gone = run_cli("fit '" + doc + "' --reproject --out '" +
                                 in.dir.file("c.sketch.json").string() + "'");
  EXPECT_EQ(gone.status, 2) << gone.err;
  EXPECT_NE(gone.err.find("square.off"), std::string::npos) << gone.err;
  EXPECT_EQ(run_cli("export '" + doc + "' --format ply --out x.ply").status, 2);
}

}  // namespace
}  // namespace sketch::testing
