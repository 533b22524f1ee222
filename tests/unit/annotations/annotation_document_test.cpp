// SPDX-License-Identifier: BSD-3-Clause
// Document version 2: every kind of annotation, stable ids, categories and the unit; and the
// migration from version 1.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "../strokes/schema_check.h"
#include "../strokes/strokes_test_support.h"
#include "sketch/document/document.h"

namespace sketch {
namespace {

using nlohmann::json;
using testing::TempFolder;

const std::string kData = SKETCH_TEST_DATA "/documents";

SurfaceHit on_plane(int surface, Vec3d p) {
  SurfaceHit h;
  h.surface = surface;
  h.point = p;
  h.normal = {0, 0, 1};
  return h;
}

SurfaceHit on_mesh(int surface, std::int64_t triangle, double b1, double b2, Vec3d p) {
  SurfaceHit h = on_plane(surface, p);
  h.triangle = triangle;
  h.b1 = b1;
  h.b2 = b2;
  return h;
}

/// A version-2 document: one mesh, one plane, categories, a closed curve with a region seed
/// (id 1: number_annotations numbers curves before markups), a landmark template with a
/// skipped point (2), a line (3) and an angle (4).
Document annotated(const TempFolder& folder) {
  Document d;
  d.meshes.push_back({folder.file("scan.off"), AffineTransform::identity(), "fnv1a64:0", nullptr});
  DrawingPlane floor;
  d.planes.push_back({floor, nullptr});
  d.unit = "um";
  d.categories = {{"bone", {0.9, 0.9, 0.8}, "cortical surface"},
                  {"tool mark", {1, 0, 0}, "", false, true}};  // hidden and locked
  Markup template_marks;
  template_marks.info = {0, "skull", "bone", "Martin's landmarks", {"adult", "left"}};
  template_marks.points = {{"nasion", on_mesh(0, 4, 0.25, 0.5, {1, 2, 3})},
                           {"bregma", std::nullopt, true},  // skipped
                           {"lambda", on_plane(1, {0.5, -1, 0})}};
  Markup line;
  line.kind = MarkupKind::line;
  line.info.label = "width";
  line.points = {{"", on_plane(1, {0, 0, 0})}, {"", on_plane(1, {3, 4, 0})}};
  Markup angle;
  angle.kind = MarkupKind::angle;
  angle.info.category = "tool mark";
  angle.points = {
      {"a", on_plane(1, {1, 0, 0})}, {"b", on_plane(1, {0, 0, 0})}, {"c", on_plane(1, {0, 1, 0})}};
  d.markups = {template_marks, line, angle};
  SurfaceCurve loop;
  loop.info.label = "cut mark";
  loop.origin = "imported";
  loop.path.points = {on_mesh(0, 1, 0.1, 0.2, {0, 0, 0}), on_mesh(0, 1, 0, 0.5, {1, 0, 0}),
                      on_mesh(0, 2, 0.5, 0, {1, 1, 0})};
  loop.path.closed = true;
  loop.region = RegionSide{on_mesh(0, 2, 0.3, 0.3, {0.6, 0.6, 0})};
  d.curves.push_back(loop);
  number_annotations(d);
  return d;
}

json saved_json(const Document& d, const TempFolder& folder, const std::string& name) {
  save_document(d, folder.file(name));
  return json::parse(testing::read_file_text(folder.file(name)));
}

TEST(DocumentVersion1, AnOldFileOpensAndSavesAsVersion1) {
  const Document old = load_document(kData + "/version1_loop.sketch.json");
  EXPECT_EQ(old.loaded_version, 1);
  ASSERT_EQ(old.strokes.size(), 1u);
  EXPECT_EQ(old.strokes[0].info.id, 1);
  EXPECT_EQ(old.strokes[0].info.label, "loop around the pole");
  EXPECT_EQ(old.next_id, 2);
  EXPECT_EQ(old.unit, "mm");
  EXPECT_EQ(old.strokes[0].stroke.samples.size(), 180u);
  EXPECT_FALSE(old.strokes[0].closed);  // version 1 had no closed strokes
  EXPECT_EQ(old.file_version(), 1);

  TempFolder folder;
  const json j = saved_json(old, folder, "same.sketch.json");
  EXPECT_EQ(j["version"], 1);
  EXPECT_TRUE(j.contains("strokes"));
  EXPECT_FALSE(j.contains("annotations"));
  const Document again = load_document(folder.file("same.sketch.json"));
  EXPECT_EQ(again.strokes[0].stroke.samples, old.strokes[0].stroke.samples);
  EXPECT_EQ(again.strokes[0].curve, old.strokes[0].curve);
}

TEST(DocumentVersion1, AVersion2FeatureSavesVersion2) {
  TempFolder folder;
  struct Case {
    const char* what;
    void (*change)(Document&);
  };
  const Case cases[] = {
      {"a category",
       [](Document& d) {
         d.categories.push_back({"bone", {}, ""});
       }},
      {"a unit", [](Document& d) { d.unit = "um"; }},
      {"a description", [](Document& d) { d.strokes[0].info.description = "rim"; }},
      {"tags", [](Document& d) { d.strokes[0].info.tags = {"a"}; }},
      {"a landmark",
       [](Document& d) {
         Markup m;
         m.points = {{"tip", on_plane(-1, {0, 0, 0})}};
         d.markups.push_back(m);
       }},
      {"a deletion (ids 1..n no more)", [](Document& d) { d.strokes.clear(); }},
  };
  for (const Case& c : cases) {
    Document d = load_document(kData + "/version1_loop.sketch.json");
    c.change(d);
    number_annotations(d);
    EXPECT_EQ(d.file_version(), 2) << c.what;
    const json j = saved_json(d, folder, "v2.sketch.json");
    EXPECT_EQ(j["version"], 2) << c.what;
    EXPECT_FALSE(j.contains("strokes")) << c.what;
    EXPECT_TRUE(j["annotations"].is_array()) << c.what;
    const Document back = load_document(folder.file("v2.sketch.json"));
    EXPECT_EQ(back.loaded_version, 2);
    EXPECT_EQ(back.strokes.size(), d.strokes.size()) << c.what;
    EXPECT_EQ(back.next_id, d.next_id) << c.what;
  }
}

TEST(DocumentVersion2, EveryKindLoadsBackIdentical) {
  TempFolder folder;
  const Document d = annotated(folder);
  const json a = saved_json(d, folder, "a.sketch.json");
  EXPECT_EQ(a["version"], 2);
  EXPECT_EQ(a["unit"], "um");
  EXPECT_EQ(a["next_id"], 5);
  ASSERT_EQ(a["annotations"].size(), 4u);
  for (std::size_t i = 0; i < 4; ++i)
    EXPECT_EQ(a["annotations"][i]["id"], i + 1);  // in id order, whatever the kind
  EXPECT_EQ(a["annotations"][0]["kind"], "curve");
  // The curve's smooth form beside its path: a closed loop of three corners ends where it began.
  const json& smooth = a["annotations"][0]["curve"];
  EXPECT_EQ(smooth["type"], "surface_path");
  ASSERT_FALSE(smooth["segments"].empty());
  EXPECT_EQ(smooth["segments"][0][0], json::array({0, 0, 0}));
  EXPECT_EQ(smooth["segments"].back()[3], json::array({0, 0, 0}));
  EXPECT_EQ(a["annotations"][2]["kind"], "line");
  EXPECT_TRUE(a["annotations"][1]["points"][1]["point"].is_null());
  EXPECT_EQ(a["annotations"][1]["points"][1]["skipped"], true);
  EXPECT_FALSE(a["annotations"][1]["points"][0].contains("skipped"));
  EXPECT_EQ(a["categories"][1]["visible"], false);
  EXPECT_EQ(a["categories"][1]["locked"], true);
  EXPECT_FALSE(a["categories"][0].contains("visible"));

  const Document b = load_document(folder.file("a.sketch.json"));
  ASSERT_EQ(b.markups.size(), 3u);
  ASSERT_EQ(b.curves.size(), 1u);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(b.markups[i].info, d.markups[i].info);
    EXPECT_EQ(b.markups[i].kind, d.markups[i].kind);
    EXPECT_EQ(b.markups[i].points, d.markups[i].points);
  }
  EXPECT_EQ(b.curves[0].path, d.curves[0].path);
  EXPECT_EQ(b.curves[0].region, d.curves[0].region);
  EXPECT_EQ(b.curves[0].origin, "imported");
  EXPECT_EQ(b.categories, d.categories);
  const json again = saved_json(b, folder, "b.sketch.json");
  EXPECT_EQ(testing::read_file_text(folder.file("a.sketch.json")),
            testing::read_file_text(folder.file("b.sketch.json")));
  (void)again;
}

TEST(DocumentVersion2, IdsAreNeverReused) {
  TempFolder folder;
  Document d = annotated(folder);
  d.markups.erase(d.markups.begin() + 1);  // the line, id 3
  const Document b =
      load_document((save_document(d, folder.file("d.sketch.json")), folder.file("d.sketch.json")));
  EXPECT_EQ(b.annotation(3), nullptr);
  ASSERT_NE(b.annotation(4), nullptr);
  EXPECT_EQ(b.annotation(4)->category, "tool mark");
  // The deleted annotation's id stays retired, after the highest one is deleted too.
  Document c = b;
  c.markups.pop_back();  // the angle, id 4, the highest
  save_document(c, folder.file("c.sketch.json"));
  Document e = load_document(folder.file("c.sketch.json"));
  EXPECT_EQ(e.take_id(), 5);
}

TEST(DocumentVersion2, UnknownKeysSurvive) {
  TempFolder folder;
  json j = saved_json(annotated(folder), folder, "a.sketch.json");
  j["x_project"] = {{"site", "Olduvai"}};
  j["annotations"][2]["x_author"] = "ada";
  j["annotations"][0]["path"]["x_source"] = 7;
  folder.write("b.sketch.json", j.dump(1));
  Document d = load_document(folder.file("b.sketch.json"));
  d.markups[0].info.label = "renamed";
  const json c = saved_json(d, folder, "c.sketch.json");
  EXPECT_EQ(c["x_project"], j["x_project"]);
  EXPECT_EQ(c["annotations"][2]["x_author"], "ada");
  EXPECT_EQ(c["annotations"][1]["label"], "renamed");
  EXPECT_EQ(c["annotations"][0]["path"]["x_source"], 7);
}

TEST(DocumentVersion2, FollowsTheSchema) {
  TempFolder folder;
  const json a = saved_json(annotated(folder), folder, "a.sketch.json");
  const json schema = json::parse(testing::read_file_text(SKETCH_SCHEMA));
  const auto problems = testing::check_schema(a, schema);
  EXPECT_TRUE(problems.empty()) << problems.front();
  json bad = a;
  bad["annotations"][1]["kind"] = "ruler";
  EXPECT_FALSE(testing::check_schema(bad, schema).empty());
  bad = a;
  bad["annotations"][0]["path"]["attachments"][0] = {0, 1};
  EXPECT_FALSE(testing::check_schema(bad, schema).empty());
}

TEST(DocumentVersion2, BadFilesSayWhereAndWhat) {
  TempFolder folder;
  const json good = saved_json(annotated(folder), folder, "a.sketch.json");
  struct Case {
    void (*spoil)(json&);
    const char* message;
  };
  const Case cases[] = {
      {[](json& j) { j["annotations"][1]["id"] = 1; },
       "annotations: two annotations have the id 1"},
      {[](json& j) { j["annotations"][1]["id"] = 0; }, "annotations[1].id"},
      {[](json& j) { j["next_id"] = 3; }, "next_id: must be above every annotation id (4)"},
      {[](json& j) { j["annotations"][2]["category"] = "teeth"; },
       "annotations[2].category: names the category \"teeth\""},
      {[](json& j) { j["annotations"][1]["kind"] = "ruler"; },
       "annotations[1].kind: unknown kind \"ruler\""},
      {[](json& j) { j["annotations"][2]["points"].push_back(j["annotations"][2]["points"][0]); },
       "annotations[2].points: a line has 2 points, not 3"},
      {[](json& j) { j["annotations"][0]["path"]["closed"] = false; },
       "annotations[0].closed: differs from path.closed"},
      {[](json& j) { j["annotations"][0]["path"]["attachments"][1][0] = 7; },
       "annotations[0].path.attachments[1][0]"},
      {[](json& j) { j["categories"][1]["name"] = "bone"; },
       "categories[1]: a second category named \"bone\""},
      {[](json& j) { j["strokes"] = json::array(); }, "version 2 keeps strokes in \"annotations\""},
      {[](json& j) { j["annotations"][1]["points"][0]["skipped"] = true; },
       "annotations[1].points[0].skipped: a skipped point has no position"},
      {[](json& j) { j["categories"][0]["locked"] = "yes"; }, "categories[0].locked"},
      {[](json& j) { j["version"] = 3; }, "newer sketch3d (document version 3"},
      {[](json& j) { j["annotations"][0]["curve"]["type"] = "bezier"; },
       "annotations[0].curve.type: must be \"surface_path\", not \"bezier\""},
      {[](json& j) { j["annotations"][0]["curve"]["segments"][0].erase(3); },
       "annotations[0].curve.segments[0]"},
  };
  for (const Case& c : cases) {
    json j = good;
    c.spoil(j);
    folder.write("bad.sketch.json", j.dump());
    try {
      (void)load_document(folder.file("bad.sketch.json"));
      ADD_FAILURE() << "accepted: " << c.message;
    } catch (const DocumentError& e) {
      EXPECT_NE(std::string(e.what()).find(c.message), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("bad.sketch.json"), std::string::npos) << e.what();
    }
  }
}

TEST(DocumentVersion2, CategoriesRenameShowAndLock) {
  TempFolder folder;
  Document d = annotated(folder);
  const Markup& angle = d.markups[2];
  EXPECT_FALSE(d.shown(angle.info));
  EXPECT_TRUE(d.locked(angle.info));
  EXPECT_TRUE(d.shown(d.markups[1].info)) << "no category: always shown";
  EXPECT_FALSE(d.locked(d.markups[1].info));
  rename_category(d, "tool mark", "cut mark");
  EXPECT_EQ(d.markups[2].info.category, "cut mark");
  EXPECT_EQ(d.categories[1].name, "cut mark");
  EXPECT_EQ(d.markups[0].info.category, "bone");
  EXPECT_TRUE(d.locked(d.markups[2].info));
  EXPECT_THROW(rename_category(d, "cut mark", "bone"), std::invalid_argument);
  EXPECT_THROW(rename_category(d, "cut mark", ""), std::invalid_argument);
  EXPECT_THROW(rename_category(d, "teeth", "x"), std::invalid_argument);
  EXPECT_NO_THROW((void)saved_json(d, folder, "renamed.sketch.json"));
  EXPECT_NO_THROW((void)load_document(folder.file("renamed.sketch.json")));
}

}  // namespace
}  // namespace sketch
