// SPDX-License-Identifier: BSD-3-Clause
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <sstream>
#include <string>
#include <vector>

#include "curve_reference.h"
#include "schema_check.h"
#include "sketch/document/exports.h"
#include "strokes_test_support.h"

namespace sketch {
namespace {

using nlohmann::json;

// The structure Slicer's published markups schema (markups-schema-v1.0.3.json) requires of the
// parts we write, restated here in the checker's JSON Schema subset (no network at test time).
const char* kSlicerMarkupsStructure = R"({
  "type": "object",
  "required": ["@schema", "markups"],
  "properties": {
    "@schema": {"type": "string"},
    "markups": {"type": "array", "items": {
      "type": "object",
      "required": ["type"],
      "properties": {
        "type": {"type": "string",
                 "enum": ["Fiducial", "Line", "Angle", "Curve", "ClosedCurve", "Plane", "ROI"]},
        "name": {"type": "string"},
        "coordinateSystem": {"type": "string", "enum": ["LPS", "RAS"]},
        "coordinateUnits": {"type": "string", "enum": ["mm", "um"]},
        "locked": {"type": "boolean"},
        "fixedNumberOfControlPoints": {"type": "boolean"},
        "labelFormat": {"type": "string"},
        "controlPoints": {"type": "array", "items": {
          "type": "object",
          "properties": {
            "id": {"type": "string"},
            "label": {"type": "string"},
            "description": {"type": "string"},
            "associatedNodeID": {"type": "string"},
            "position": {"type": "array", "items": {"type": "number"}, "minItems": 3, "maxItems": 3},
            "orientation": {"type": "array", "items": {"type": "number"}, "minItems": 9, "maxItems": 9},
            "selected": {"type": "boolean"},
            "locked": {"type": "boolean"},
            "visibility": {"type": "boolean"},
            "positionStatus": {"type": "string", "enum": ["undefined", "preview", "defined"]}
          }}},
        "display": {"type": "object", "properties": {
          "visibility": {"type": "boolean"},
          "opacity": {"type": "number", "minimum": 0, "maximum": 1},
          "color": {"type": "array", "items": {"type": "number", "minimum": 0, "maximum": 1},
                    "minItems": 3, "maxItems": 3},
          "selectedColor": {"type": "array", "items": {"type": "number", "minimum": 0, "maximum": 1},
                            "minItems": 3, "maxItems": 3},
          "propertiesLabelVisibility": {"type": "boolean"},
          "pointLabelsVisibility": {"type": "boolean"},
          "textScale": {"type": "number", "minimum": 0},
          "glyphType": {"type": "string", "enum": ["Vertex2D", "Dash2D", "Cross2D", "ThickCross2D",
            "Triangle2D", "Square2D", "Circle2D", "Diamond2D", "Arrow2D", "ThickArrow2D",
            "HookedArrow2D", "StarBurst2D", "Sphere3D", "Diamond3D"]},
          "glyphScale": {"type": "number", "minimum": 0},
          "glyphSize": {"type": "number", "minimum": 0},
          "useGlyphScale": {"type": "boolean"},
          "sliceProjection": {"type": "boolean"},
          "lineThickness": {"type": "number"}
        }}
      }}}
  }
})";

Document two_stroke_document() {
  Document doc;
  const Camera c = testing::looking_down(5);
  Scene scene;
  scene.add_mesh(testing::grid_mesh(4, 0.4f), AffineTransform::translation({-0.6, 0, 0}));
  scene.add_mesh(testing::grid_mesh(4, 0.4f), AffineTransform::translation({0.6, 0, 0}));
  for (int k = 0; k < 2; ++k) {
    Stroke s;
    s.camera = c;
    s.samples = testing::wavy_samples(c, 200, 10 + 10 * k);
    s.settings.tolerance_px = 0.05;  // a fine fit: several segments per piece
    DrawnStroke d = draw_stroke(scene, s);
    d.info.label = k ? "ridge, \"left\"" : "";
    doc.strokes.push_back(std::move(d));
  }
  return doc;
}

std::vector<std::string> csv_cells(const std::string& line) {
  std::vector<std::string> cells;
  std::string cell;
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted && c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
      cell += '"';
      ++i;
    } else if (c == '"') {
      quoted = !quoted;
    } else if (c == ',' && !quoted) {
      cells.push_back(cell);
      cell.clear();
    } else {
      cell += c;
    }
  }
  cells.push_back(cell);
  return cells;
}

/// The CSV of `doc` has one row per curve point of the contract (see curve_reference.h), at
/// `steps` steps per segment, each where the test's own Bézier evaluation puts it.
void expect_csv_rows(const Document& doc, const std::string& text, int steps) {
  std::istringstream in(text);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "stroke,piece,index,x,y,z,width,pressure,arc_length,surface,triangle,label");
  std::vector<std::vector<std::string>> rows;
  while (std::getline(in, line))
    rows.push_back(csv_cells(line));
  std::size_t expected = 0;
  for (const auto& s : doc.strokes)
    expected += testing::reference_point_count(s.curve, steps);
  ASSERT_EQ(rows.size(), expected) << steps << " steps per segment";
  std::size_t row = 0;
  for (std::size_t s = 0; s < doc.strokes.size(); ++s) {
    const auto pieces = testing::reference_curve_points(doc.strokes[s].curve, steps);
    for (std::size_t k = 0; k < pieces.size(); ++k)
      for (std::size_t i = 0; i < pieces[k].size(); ++i, ++row) {
        const auto& r = rows[row];
        ASSERT_EQ(r.size(), 12u) << row;
        EXPECT_EQ(r[0], std::to_string(s)) << row;
        EXPECT_EQ(r[1], std::to_string(k)) << row;
        EXPECT_EQ(r[2], std::to_string(i)) << row;
        const Vec3d p{std::stod(r[3]), std::stod(r[4]), std::stod(r[5])};
        EXPECT_TRUE(testing::same_point(p, pieces[k][i].position))
            << "stroke " << s << " piece " << k << " point " << i;
        EXPECT_NEAR(std::stod(r[7]), pieces[k][i].pressure, 1e-12) << row;
        EXPECT_NEAR(std::stod(r[6]), doc.strokes[s].width * pieces[k][i].pressure, 1e-12) << row;
        EXPECT_EQ(r[11], doc.strokes[s].info.label) << row;
      }
  }
}

TEST(Exports, CsvHasOneRowPerCurvePoint) {
  const Document doc = two_stroke_document();
  ASSERT_EQ(doc.strokes[0].projection.pieces.size(), 2u);  // the gap between the two meshes
  // Pieces of several segments, so that the joints between segments are exported too.
  for (const auto& s : doc.strokes)
    for (const std::size_t n : s.curve.piece_segments)
      EXPECT_GE(n, 2u);
  // The default is the documented one.
  std::ostringstream out;
  write_csv(doc, out);
  expect_csv_rows(doc, out.str(), testing::kDocumentedStepsPerSegment);
  EXPECT_NE(out.str().find("\"ridge, \"\"left\"\"\""), std::string::npos) << "quoted label";
  // And another number of steps is honoured.
  ExportOptions coarse;
  coarse.points_per_segment = 3;
  std::ostringstream out3;
  write_csv(doc, out3, coarse);
  expect_csv_rows(doc, out3.str(), 3);
}

TEST(Exports, ObjHasOnePolylinePerPiece) {
  const Document doc = two_stroke_document();
  std::ostringstream out;
  write_obj(doc, out);
  std::istringstream in(out.str());
  std::vector<Vec3d> v;
  std::vector<std::vector<std::size_t>> l;
  std::size_t o = 0;
  for (std::string line; std::getline(in, line);) {
    std::istringstream s(line);
    std::string tag;
    s >> tag;
    if (tag == "v") {
      Vec3d p;
      ASSERT_TRUE(s >> p.x >> p.y >> p.z) << line;
      v.push_back(p);
    }
    if (tag == "o") ++o;
    if (tag == "l") {
      l.emplace_back();
      for (std::size_t i; s >> i;)
        l.back().push_back(i);
    }
  }
  EXPECT_EQ(o, 2u);
  // One polyline per piece, through the piece's points in order, as the test evaluates them.
  std::vector<std::vector<testing::ReferencePoint>> pieces;
  std::size_t expected_vertices = 0;
  for (const auto& s : doc.strokes) {
    for (auto& piece : testing::reference_curve_points(s.curve))
      pieces.push_back(std::move(piece));
    expected_vertices += testing::reference_point_count(s.curve);
  }
  EXPECT_EQ(v.size(), expected_vertices);
  ASSERT_EQ(l.size(), pieces.size());
  EXPECT_EQ(l.size(),
            doc.strokes[0].projection.pieces.size() + doc.strokes[1].projection.pieces.size());
  for (std::size_t k = 0; k < pieces.size(); ++k) {
    ASSERT_EQ(l[k].size(), pieces[k].size()) << "piece " << k;
    for (std::size_t i = 0; i < l[k].size(); ++i) {
      ASSERT_GE(l[k][i], 1u);
      ASSERT_LE(l[k][i], v.size());
      EXPECT_TRUE(testing::same_point(v[l[k][i] - 1], pieces[k][i].position))
          << "piece " << k << " point " << i;
    }
  }
}

TEST(Exports, MarkupsFollowSlicersSchema) {
  const Document doc = two_stroke_document();
  std::ostringstream out;
  write_markups(doc, out);
  const json m = json::parse(out.str());
  const auto problems = testing::check_schema(m, json::parse(kSlicerMarkupsStructure));
  EXPECT_TRUE(problems.empty()) << problems.front();
  EXPECT_EQ(m["@schema"],
            "https://raw.githubusercontent.com/slicer/slicer/master/Modules/Loadable/Markups/"
            "Resources/Schema/markups-schema-v1.0.3.json#");
  ASSERT_EQ(m["markups"].size(), 4u);  // two pieces per stroke
  EXPECT_EQ(m["markups"][0]["type"], "Curve");
  EXPECT_EQ(m["markups"][0]["coordinateSystem"], "LPS");
  EXPECT_EQ(m["markups"][0]["controlPoints"][0]["positionStatus"], "defined");
  // The checker catches what Slicer would refuse.
  json bad = m;
  bad["markups"][0]["controlPoints"][0]["position"] = {1, 2};
  bad["markups"][1]["type"] = "OpenCurve";
  EXPECT_EQ(testing::check_schema(bad, json::parse(kSlicerMarkupsStructure)).size(), 2u);
  ExportOptions ras;
  ras.markups_coordinate_system = "RAS";
  std::ostringstream out2;
  write_markups(doc, out2, ras);
  EXPECT_EQ(json::parse(out2.str())["markups"][0]["coordinateSystem"], "RAS");
}

TEST(Exports, VtpIsWellFormedText) {
  const Document doc = two_stroke_document();
  std::ostringstream out;
  write_vtp(doc, out);
  const std::string text = out.str();
  EXPECT_EQ(text.rfind("<?xml", 0), 0u);
  for (const char* name : {"\"width\"", "\"pressure\"", "\"arc_length\"", "\"triangle_id\"",
                           "\"label\"", "NumberOfLines=\"4\""})
    EXPECT_NE(text.find(name), std::string::npos) << name;
  EXPECT_EQ(export_format_of("a/b.mrk.json"), ExportFormat::markups);
  EXPECT_EQ(parse_export_format("vtp"), ExportFormat::vtp);
  EXPECT_THROW(parse_export_format("ply"), std::invalid_argument);
}

}  // namespace
}  // namespace sketch
