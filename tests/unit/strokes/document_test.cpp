// SPDX-License-Identifier: BSD-3-Clause
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <fstream>
#include <sstream>

#include "schema_check.h"
#include "sketch/document/document.h"
#include "sketch/mesh/content_hash.h"
#include "sketch/mesh/off_file.h"
#include "strokes_test_support.h"

namespace sketch {
namespace {

using nlohmann::json;
using testing::TempFolder;

std::string off_text(const TriangleMesh& m) {
  std::ostringstream s;
  s.precision(9);
  s << "OFF\n" << m.positions.size() << " " << m.triangles.size() << " 0\n";
  for (const auto& p : m.positions)
    s << p.x << " " << p.y << " " << p.z << "\n";
  for (const auto& t : m.triangles)
    s << "3 " << t[0] << " " << t[1] << " " << t[2] << "\n";
  return s.str();
}

/// A version-1 document with one mesh file (a sphere), one plane and three strokes (the
/// version-2 document is tested in tests/unit/annotations).
struct Fixture {
  TempFolder folder;
  std::shared_ptr<const TriangleMesh> mesh;
  Document doc;
  Scene scene;

  Fixture() {
    const std::string path = folder.write("sphere.off", off_text(*testing::sphere_mesh(16, 32, 1)));
    mesh = std::make_shared<const TriangleMesh>(read_off_file(path));
    doc.meshes.push_back(
        {path, AffineTransform::translation({0.1, 0, 0}), file_content_hash(path), nullptr});
    DrawingPlane floor;
    floor.point = {0, 0, -1.5};
    doc.planes.push_back({floor, nullptr});
    doc.loaded_version = 1;
    scene = make_scene(doc, {mesh});
    const Camera c = testing::looking_down(5);
    for (int k = 0; k < 3; ++k) {
      Stroke s;
      s.camera = c;
      s.samples = testing::wavy_samples(c, 120 + 40 * k, 20 + 20 * k);
      s.settings.placement = k == 2 ? Placement::meshes_then_plane : Placement::meshes;
      s.settings.on_miss = k == 1 ? OnMiss::plane : OnMiss::split;
      s.settings.close_px = 0;  // version 1 has no closed strokes
      DrawnStroke d = draw_stroke(scene, s);
      d.info.label = "stroke " + std::to_string(k) + " — ünïcode";
      d.color = {0.1 * k, 0.5, 1};
      doc.strokes.push_back(std::move(d));
    }
  }
};

TEST(Document, SaveLoadSaveIsByteIdentical) {
  Fixture f;
  const auto a = f.folder.file("a.sketch.json");
  save_document(f.doc, a);
  const Document loaded = load_document(a);
  ASSERT_EQ(loaded.strokes.size(), 3u);
  for (std::size_t k = 0; k < 3; ++k) {
    const DrawnStroke &x = f.doc.strokes[k], &y = loaded.strokes[k];
    EXPECT_EQ(x.stroke.samples, y.stroke.samples);
    EXPECT_EQ(x.stroke.settings, y.stroke.settings);
    EXPECT_EQ(x.curve, y.curve);
    EXPECT_EQ(x.projection.pieces, y.projection.pieces);
    EXPECT_EQ(x.info.label, y.info.label);
    EXPECT_EQ(x.color, y.color);
    EXPECT_DOUBLE_EQ(x.length(), y.length());
    for (std::size_t i = 0; i < x.projection.points.size(); ++i) {
      ASSERT_EQ(x.projection.points[i].has_value(), y.projection.points[i].has_value());
      if (!x.projection.points[i]) continue;
      EXPECT_EQ(x.projection.points[i]->point, y.projection.points[i]->point);
      EXPECT_EQ(x.projection.points[i]->triangle, y.projection.points[i]->triangle);
      EXPECT_EQ(x.projection.points[i]->b1, y.projection.points[i]->b1);
    }
  }
  EXPECT_EQ(loaded.meshes[0].path, f.doc.meshes[0].path);
  EXPECT_EQ(loaded.meshes[0].transform, f.doc.meshes[0].transform);
  const auto b = f.folder.file("b.sketch.json");
  save_document(loaded, b);
  EXPECT_EQ(testing::read_file_text(a), testing::read_file_text(b));
  // The mesh path is stored relative to the document.
  const json j = json::parse(testing::read_file_text(a));
  EXPECT_EQ(j["meshes"][0]["path"], "sphere.off");
  EXPECT_EQ(j["format"], "sketch3d");
  EXPECT_EQ(j["version"], 1);  // a version-1 document stays version 1
  EXPECT_TRUE(check_mesh_files(loaded).empty());
  // Refitting the loaded document reproduces the curves exactly (deterministic).
  Document refitted = loaded;
  for (auto& s : refitted.strokes)
    refit(s);
  for (std::size_t k = 0; k < 3; ++k)
    EXPECT_EQ(refitted.strokes[k].curve, f.doc.strokes[k].curve);
  // Reprojecting from the raw samples does too.
  for (auto& s : refitted.strokes)
    reproject(s, f.scene);
  for (std::size_t k = 0; k < 3; ++k)
    EXPECT_EQ(refitted.strokes[k].curve, f.doc.strokes[k].curve);
}

TEST(Document, SavedDocumentsFollowTheSchema) {
  Fixture f;
  const auto a = f.folder.file("a.sketch.json");
  save_document(f.doc, a);
  const json schema = json::parse(testing::read_file_text(SKETCH_SCHEMA));
  const auto problems = testing::check_schema(json::parse(testing::read_file_text(a)), schema);
  EXPECT_TRUE(problems.empty()) << problems.front();
  // The checker does catch a broken document.
  json bad = json::parse(testing::read_file_text(a));
  bad["strokes"][0]["curve"]["segments"][0].erase(0);
  EXPECT_FALSE(testing::check_schema(bad, schema).empty());
}

TEST(Document, UnknownKeysSurvive) {
  Fixture f;
  const auto a = f.folder.file("a.sketch.json");
  save_document(f.doc, a);
  json j = json::parse(testing::read_file_text(a));
  j["future_top"] = {{"nested", {1, 2, 3}}};
  j["meshes"][0]["material"] = "bone";
  j["planes"][0]["name"] = "floor";
  j["strokes"][1]["author"] = "ada";
  j["strokes"][1]["camera"]["clipping_range"] = {0.1, 100};
  j["strokes"][1]["curve"]["knots"] = json::array();
  f.folder.write("b.sketch.json", j.dump(1));
  Document d = load_document(f.folder.file("b.sketch.json"));
  d.strokes[1].info.label = "renamed";
  save_document(d, f.folder.file("c.sketch.json"));
  const json c = json::parse(testing::read_file_text(f.folder.file("c.sketch.json")));
  EXPECT_EQ(c["future_top"], j["future_top"]);
  EXPECT_EQ(c["meshes"][0]["material"], "bone");
  EXPECT_EQ(c["planes"][0]["name"], "floor");
  EXPECT_EQ(c["strokes"][1]["author"], "ada");
  EXPECT_EQ(c["strokes"][1]["camera"]["clipping_range"],
            j["strokes"][1]["camera"]["clipping_range"]);
  EXPECT_EQ(c["strokes"][1]["curve"]["knots"], json::array());
  EXPECT_EQ(c["strokes"][1]["label"], "renamed");
  EXPECT_FALSE(c["strokes"][0].contains("author"));
}

TEST(Document, AttachedPointsFollowTheirMesh) {
  Fixture f;
  DrawnStroke& s = f.doc.strokes[0];
  const AffineTransform before = f.scene.transform(0);
  const DrawnStroke original = s;
  const AffineTransform after = AffineTransform::translation({0.5, -1, 2}) *
                                AffineTransform::rotation({0.3, 1, 0.2}, 40) *
                                AffineTransform::scaling(1.7);
  f.scene.set_transform(0, after);
  const std::size_t moved = follow_surfaces(s, f.scene);
  EXPECT_EQ(moved, original.projection.hit_count());
  const AffineTransform delta = after * before.inverse();
  for (std::size_t i = 0; i < s.projection.points.size(); ++i) {
    if (!original.projection.points[i]) continue;
    const Vec3d expected = delta.apply_point(original.projection.points[i]->point);
    EXPECT_NEAR(length(s.projection.points[i]->point - expected), 0, 1e-12 * 10) << i;
    EXPECT_EQ(s.projection.points[i]->triangle, original.projection.points[i]->triangle);
  }
  // The refitted curve is the moved curve, within the tolerance.
  EXPECT_NEAR(s.length(), original.length() * 1.7, original.length() * 1.7 * 1e-2);
  // Moving back restores the points.
  f.scene.set_transform(0, before);
  follow_surfaces(s, f.scene);
  for (std::size_t i = 0; i < s.projection.points.size(); ++i)
    if (original.projection.points[i])
      EXPECT_NEAR(length(s.projection.points[i]->point - original.projection.points[i]->point), 0,
                  1e-12 * 10);
}

TEST(Document, ChangedOrMissingMeshesWarn) {
  Fixture f;
  const auto a = f.folder.file("a.sketch.json");
  save_document(f.doc, a);
  std::ofstream(f.folder.file("sphere.off"), std::ios::app) << "# edited\n";
  auto w = check_mesh_files(load_document(a));
  ASSERT_EQ(w.size(), 1u);
  EXPECT_NE(w[0].find("changed since the document was saved"), std::string::npos) << w[0];
  EXPECT_NE(w[0].find("sphere.off"), std::string::npos) << w[0];
  std::filesystem::remove(f.folder.file("sphere.off"));
  w = check_mesh_files(load_document(a));
  ASSERT_EQ(w.size(), 1u);
  EXPECT_NE(w[0].find("file not found"), std::string::npos) << w[0];
}

TEST(Document, SavingIsAtomicAndLeavesNoTemporaryFiles) {
  Fixture f;
  const auto a = f.folder.file("a.sketch.json");
  save_document(f.doc, a);
  save_document(f.doc, a);  // over an existing file
  int files = 0;
  for (const auto& e : std::filesystem::directory_iterator(f.folder.file("")))
    files += e.path().filename().string().find(".XXXX") == std::string::npos ? 1 : 100;
  EXPECT_EQ(files, 2);  // sphere.off and a.sketch.json
  EXPECT_THROW(save_document(f.doc, f.folder.file("no/such/folder/x.sketch.json")), DocumentError);
}

std::string minimal_stroke(const std::string& samples, const std::string& points,
                           const std::string& attachments, const std::string& pieces) {
  return R"({"camera": {"position": [0,0,5], "focal_point": [0,0,0], "view_up": [0,1,0],
    "view_angle": 30, "parallel_projection": false, "parallel_scale": 1, "viewport": [400,300]},
    "samples": )" +
         samples + R"(, "points": )" + points + R"(, "attachments": )" + attachments +
         R"(, "pieces": )" + pieces + R"(, "curve": {"type": "bezier", "segments": []}})";
}

std::string doc_with(const std::string& strokes, const std::string& extra = "") {
  return R"({"format": "sketch3d", "version": 1, "planes": [{"point": [0,0,0], "normal": [0,0,1]}],
    "strokes": [)" +
         strokes + "]" + extra + "}";
}

TEST(Document, BadAndHostileDocumentsGiveClearErrors) {
  TempFolder folder;
  const std::string good_stroke = minimal_stroke("[[1,2,1,0,0,0],[3,4,1,0,0,0.1]]",
                                                 "[[0,0,0],null]", "[[0,-1,0,0],null]", "[[0,0]]");
  {
    const auto p = folder.write("good.sketch.json", doc_with(good_stroke));
    const Document d = load_document(p);
    ASSERT_EQ(d.strokes.size(), 1u);
    EXPECT_EQ(d.strokes[0].projection.hit_count(), 1u);
  }
  std::string huge = "[";
  for (std::size_t i = 0; i <= kMaxStrokeSamples; ++i)
    huge += i ? ",0" : "0";
  huge += "]";
  const std::string deep = std::string(100000, '[') + std::string(100000, ']');
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"", "empty"},
      {"{\"format\": \"sketch3d\", \"version\": 1, \"strokes\": [", "truncated"},
      {"not json at all", "not valid JSON"},
      {"[1, 2, 3]", "not a sketch3d document"},
      {R"({"format": "other", "version": 1})", "not a sketch3d document"},
      {R"({"format": "sketch3d", "version": 3})", "newer sketch3d (document version 3"},
      {R"({"format": "sketch3d", "version": "1"})", "version: expected an integer"},
      {R"({"format": "sketch3d", "version": 0})", "version: must be 1 or more"},
      {R"({"format": "sketch3d", "version": 1, "strokes": {}})", "strokes: expected an array"},
      {doc_with(minimal_stroke("[[1,\"2\",1,0,0,0]]", "[null]", "[null]", "[]")),
       "strokes[0].samples[0][1]: expected a number, got a string"},
      {doc_with(minimal_stroke("[[1,2,1,0,0,NaN]]", "[null]", "[null]", "[]")), "not valid JSON"},
      // A number too large for a double: the message names the number and the overflow.
      {doc_with(minimal_stroke("[[1,2,1,0,0,1e999]]", "[null]", "[null]", "[]")),
       "overflow parsing '1e999'"},
      {doc_with(minimal_stroke("[[1,2,1,0,0]]", "[null]", "[null]", "[]")),
       "strokes[0].samples[0]: expected 6 elements"},
      {doc_with(minimal_stroke(huge, "[]", "[]", "[]")), "more than the limit"},
      {deep, "nested deeper"},
      {doc_with(minimal_stroke("[[1,2,1,0,0,0]]", "[]", "[]", "[]")),
       "strokes[0].points: has 0 entries for 1 samples"},
      {doc_with(minimal_stroke("[[1,2,1,0,0,0]]", "[[0,0,0]]", "[[5,-1,0,0]]", "[[0,0]]")),
       "strokes[0].attachments[0][0]: 5 is out of range"},
      {doc_with(minimal_stroke("[[1,2,1,0,0,0]]", "[[0,0,0]]", "[[0,3,0,0]]", "[[0,0]]")),
       "only points on meshes have triangles"},
      {doc_with(minimal_stroke("[[1,2,1,0,0,0]]", "[null]", "[null]", "[[0,0]]")),
       "sample 0 has no point"},
      {doc_with(minimal_stroke("[[1,2,1,0,0,0]]", "[[0,0,0]]", "[[0,-1,0,0]]", "[[0,3]]")),
       "strokes[0].pieces[0][1]: 3 is out of range"},
      {doc_with(R"({"camera": {"position": [0,0,0], "focal_point": [0,0,0], "view_up": [0,1,0],
         "view_angle": 30, "viewport": [400,300]}, "samples": [], "points": [], "attachments": [],
         "pieces": [], "curve": {"type": "bezier", "segments": []}})"),
       "strokes[0].camera: camera: focal_point equals position"},
      {R"({"format": "sketch3d", "version": 1, "meshes": [{"path": "m.off", "transform": [1,0,0,0, 0,1,0,0, 0,0,1,0, 0,0,1,1]}]})",
       "meshes[0].transform: the last row must be 0 0 0 1"},
      {R"({"format": "sketch3d", "version": 1, "planes": [{"point": [0,0,0], "normal": [0,0,0]}]})",
       "planes[0].normal: the normal is zero"},
  };
  for (const auto& [text, expected] : cases) {
    ASSERT_FALSE(expected.empty()) << "every case names its message: " << text.substr(0, 200);
    const std::string path = folder.write("bad.sketch.json", text);
    try {
      load_document(path);
      ADD_FAILURE() << "accepted: " << text.substr(0, 200);
    } catch (const DocumentError& e) {
      const std::string what = e.what();
      EXPECT_EQ(what.rfind(path + ": ", 0), 0u) << what;
      EXPECT_NE(what.find(expected), std::string::npos) << what;
    }
    // Loading never touches the file.
    EXPECT_EQ(testing::read_file_text(path), text);
  }
  EXPECT_THROW(load_document(folder.file("missing.sketch.json")), DocumentError);
}

}  // namespace
}  // namespace sketch
