#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <sstream>

#include "schema_check.h"
#include "sketch/exports.h"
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
    DrawnStroke d = draw_stroke(scene, s);
    d.label = k ? "ridge, \"left\"" : "";
    doc.strokes.push_back(std::move(d));
  }
  return doc;
}

TEST(Exports, CsvHasOneRowPerCurvePoint) {
  const Document doc = two_stroke_document();
  ASSERT_EQ(doc.strokes[0].projection.pieces.size(), 2u);  // the gap between the two meshes
  std::ostringstream out;
  write_csv(doc, out);
  std::istringstream in(out.str());
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "stroke,piece,index,x,y,z,width,pressure,arc_length,surface,triangle,label");
  std::size_t rows = 0, expected = 0;
  for (const auto& s : doc.strokes)
    for (std::size_t n : s.curve.piece_segments)
      expected += n * 8 + 1;
  bool quoted = false;
  while (std::getline(in, line)) {
    ++rows;
    quoted = quoted || line.find("\"ridge, \"\"left\"\"\"") != std::string::npos;
  }
  EXPECT_EQ(rows, expected);
  EXPECT_TRUE(quoted);
}

TEST(Exports, ObjHasOnePolylinePerPiece) {
  const Document doc = two_stroke_document();
  std::ostringstream out;
  write_obj(doc, out);
  std::istringstream in(out.str());
  std::size_t v = 0, l = 0, o = 0, max_index = 0;
  for (std::string line; std::getline(in, line);) {
    std::istringstream s(line);
    std::string tag;
    s >> tag;
    if (tag == "v") ++v;
    if (tag == "o") ++o;
    if (tag == "l") {
      ++l;
      for (std::size_t i; s >> i;)
        max_index = std::max(max_index, i);
    }
  }
  EXPECT_EQ(o, 2u);
  EXPECT_EQ(l, doc.strokes[0].projection.pieces.size() + doc.strokes[1].projection.pieces.size());
  EXPECT_EQ(max_index, v);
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
