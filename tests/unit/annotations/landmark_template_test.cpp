// SPDX-License-Identifier: BSD-3-Clause
// Landmark templates (reading text and JSON, clear errors), the template walk (place, skip,
// redo, reorder, following an undo), and placing, picking and sliding markup points.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <memory>
#include <random>

#include "../test_meshes.h"
#include "sketch/annotations/landmark_template.h"
#include "sketch/annotations/markup_pointer.h"
#include "sketch/io/parse_error.h"
#include "sketch/mesh/mesh.h"

namespace sketch {
namespace {

std::string error_of(const std::string& text, const std::string& file = "t.txt") {
  try {
    landmark_template_from_text(text, file);
  } catch (const ParseError& e) {
    return e.what();
  }
  return "no error";
}

TEST(LandmarkTemplate, PlainTextSkipsCommentsAndBlankLinesAndTrims) {
  const LandmarkTemplate t = landmark_template_from_text(
      "# skull, midline first\n nasion \n\n\tbregma\r\nlambda", "t.txt");
  EXPECT_EQ(t.names, (std::vector<std::string>{"nasion", "bregma", "lambda"}));
  EXPECT_EQ(t.name, "");
}

TEST(LandmarkTemplate, JsonArrayAndObjectForms) {
  EXPECT_EQ(landmark_template_from_text(R"(["a", "b"])", "t.json").names,
            (std::vector<std::string>{"a", "b"}));
  const LandmarkTemplate t = landmark_template_from_text(
      R"({"name": "Skull 12", "landmarks": ["nasion", {"name": "bregma"}]})", "t.json");
  EXPECT_EQ(t.name, "Skull 12");
  EXPECT_EQ(t.names, (std::vector<std::string>{"nasion", "bregma"}));
}

TEST(LandmarkTemplate, ErrorsNameTheFileAndThePlace) {
  EXPECT_EQ(error_of("a\nb\n# c\na\n"), "t.txt:4: \"a\" is named twice (first at line 1)");
  EXPECT_EQ(error_of("  \n# only a comment\n"), "t.txt: the template names no landmarks");
  EXPECT_EQ(error_of(""), "t.txt: the template names no landmarks");
  EXPECT_EQ(error_of(R"({"landmarks": ["a", 3]})", "t.json"),
            "t.json: landmarks[1]: expected a string, got a number");
  EXPECT_EQ(error_of(R"({"landmarks": ["a", ""]})", "t.json"),
            "t.json: landmarks[1]: an empty landmark name");
  EXPECT_EQ(error_of(R"({"name": "x"})", "t.json"), "t.json: missing \"landmarks\"");
  EXPECT_NE(error_of("[\"a\", ", "t.json").find("t.json"), std::string::npos);
  EXPECT_NE(error_of(std::string(300, 'x')).find("t.txt:1: a landmark name of 300 bytes"),
            std::string::npos);
}

TEST(LandmarkTemplate, FileNameNamesTheTemplate) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("sketch_template_" + std::to_string(std::random_device{}()));
  std::filesystem::create_directories(dir);
  const auto path = dir / "skull.landmarks.txt";
  std::ofstream(path) << "nasion\nbregma\n";
  EXPECT_EQ(load_landmark_template(path).name, "skull.landmarks");
  const auto json = dir / "face.json";
  std::ofstream(json) << R"(["a"])";
  EXPECT_EQ(load_landmark_template(json).name, "face");
  EXPECT_THROW(load_landmark_template(dir), ParseError);
  EXPECT_THROW(load_landmark_template(dir / "missing.txt"), ParseError);
  std::filesystem::remove_all(dir);
}

SurfaceHit hit_at(double x) {
  SurfaceHit h;
  h.surface = 0;
  h.triangle = 0;
  h.point = {x, 0, 0};
  return h;
}

Markup twelve() {
  LandmarkTemplate t{"skull", {}};
  for (int i = 1; i <= 12; ++i)
    t.names.push_back("L" + std::to_string(i));
  t.names[2] = "nasion";
  return template_markup(t);
}

TEST(TemplateWalk, PlacesInOrderAndSaysWhatComesNext) {
  Markup m = twelve();
  EXPECT_EQ(m.info.label, "skull");
  TemplateWalk walk;
  EXPECT_EQ(walk.prompt(m), "1 of 12: L1");
  ASSERT_TRUE(walk.place(m, hit_at(1)));
  ASSERT_TRUE(walk.place(m, hit_at(2)));
  EXPECT_EQ(walk.prompt(m), "3 of 12: nasion");
  EXPECT_EQ(m.points[1].position->point.x, 2);
  EXPECT_FALSE(m.points[2].position);
}

TEST(TemplateWalk, SkipRedoAndDone) {
  Markup m = twelve();
  TemplateWalk walk;
  walk.place(m, hit_at(1));
  ASSERT_TRUE(walk.skip(m));  // L2
  EXPECT_TRUE(m.points[1].skipped);
  EXPECT_FALSE(m.points[1].position);
  EXPECT_EQ(walk.current(m), 2u);
  walk.redo(m, 0);  // place L1 again
  EXPECT_FALSE(m.points[0].position);
  EXPECT_EQ(walk.prompt(m), "1 of 12: L1");
  walk.place(m, hit_at(10));
  EXPECT_EQ(m.points[0].position->point.x, 10);
  EXPECT_EQ(walk.current(m), 2u) << "after a redo the walk goes on where it was";
  for (int i = 0; i < 10; ++i)
    walk.place(m, hit_at(i));
  EXPECT_FALSE(walk.current(m));
  EXPECT_EQ(walk.prompt(m), "12 landmarks: 11 placed, 1 skipped");
  EXPECT_FALSE(walk.place(m, hit_at(0)));
  EXPECT_FALSE(walk.skip(m));
  walk.redo(m, 1);  // the skipped one after all
  EXPECT_FALSE(m.points[1].skipped);
  EXPECT_EQ(walk.prompt(m), "2 of 12: L2");
}

TEST(TemplateWalk, RedoOfALaterPointJumpsThereThenComesBack) {
  Markup m = twelve();
  TemplateWalk walk;
  walk.redo(m, 5);
  EXPECT_EQ(walk.prompt(m), "6 of 12: L6");
  walk.place(m, hit_at(6));
  EXPECT_TRUE(m.points[5].position);
  EXPECT_EQ(walk.prompt(m), "1 of 12: L1");
}

TEST(TemplateWalk, FollowsAnUndoneMarkup) {
  Markup m = twelve();
  TemplateWalk walk;
  walk.place(m, hit_at(1));
  const Markup before = m;
  walk.place(m, hit_at(2));
  EXPECT_EQ(walk.current(m), 2u);
  m = before;  // what undo gives back
  EXPECT_EQ(walk.current(m), 1u);
}

TEST(TemplateWalk, ReorderKeepsThePoints) {
  Markup m = twelve();
  TemplateWalk walk;
  walk.place(m, hit_at(7));
  move_point(m, 0, 3);
  EXPECT_EQ(m.points[3].name, "L1");
  EXPECT_EQ(m.points[3].position->point.x, 7);
  EXPECT_EQ(m.points[2].name, "L4");
  EXPECT_EQ(m.points[0].name, "L2");
  EXPECT_EQ(walk.prompt(m), "1 of 12: L2");
  move_point(m, 3, 0);
  EXPECT_EQ(m.points[0].name, "L1");
  EXPECT_EQ(m.points[3].name, "L4");
  EXPECT_THROW(move_point(m, 12, 0), std::out_of_range);
}

/// A flat 20 x 20 grid over [0,1]^2 in z = 0, seen from above.
struct GridView {
  Scene scene;
  Camera camera;
  GridView() {
    auto mesh = std::make_shared<TriangleMesh>(testing::grid(20));
    scene.add_mesh(mesh, AffineTransform{});
    camera.position = {0.5, 0.5, 3};
    camera.focal_point = {0.5, 0.5, 0};
    camera.viewport_width = 400;
    camera.viewport_height = 400;
  }
};

TEST(MarkupPointer, PlacesWhereTheRayMeetsTheMesh) {
  GridView g;
  StrokeSettings settings;
  settings.placement = Placement::meshes;
  const Vec3d target{0.33, 0.71, 0};
  const Vec3d d = g.camera.to_display(target);
  const auto hit = place_point(g.scene, g.camera, d.x, d.y, settings);
  ASSERT_TRUE(hit);
  EXPECT_EQ(hit->surface, 0);
  EXPECT_GE(hit->triangle, 0);
  EXPECT_NEAR(hit->point.x, 0.33, 1e-6);  // float mesh
  EXPECT_NEAR(hit->point.y, 0.71, 1e-6);
  EXPECT_FALSE(place_point(g.scene, g.camera, 1, 1, settings)) << "off the grid";
}

TEST(MarkupPointer, PicksTheNearestPointWithinTheRadius) {
  GridView g;
  std::vector<Markup> markups(2);
  for (double x : {0.2, 0.6}) {
    SurfaceHit h;
    h.surface = 0;
    h.point = {x, 0.5, 0};
    markups[x > 0.5 ? 1 : 0].points.push_back({"p", h, false});
  }
  markups[1].points.push_back({"unplaced", std::nullopt, false});
  const Vec3d d = g.camera.to_display({0.6, 0.5, 0});
  const auto picked = point_under_pointer(markups, g.camera, d.x + 3, d.y, 8);
  ASSERT_TRUE(picked);
  EXPECT_EQ(*picked, (MarkupPoint{1, 0}));
  EXPECT_FALSE(point_under_pointer(markups, g.camera, d.x + 9, d.y, 8));
  EXPECT_FALSE(point_under_pointer(markups, g.camera, d.x, d.y, 8,
                                   [](const Markup& m) { return m.points.size() == 1; }));
}

TEST(MarkupPointer, SlidesOnItsOwnSurfaceOnly) {
  GridView g;
  const int plane = g.scene.add_plane(DrawingPlane{{0, 0, 0.5}, {0, 0, 1}});
  const Vec3d d = g.camera.to_display({0.4, 0.4, 0});
  const auto on_mesh = slide_point(g.scene, g.camera, d.x, d.y, 0);
  ASSERT_TRUE(on_mesh) << "the plane above the grid does not catch it";
  EXPECT_EQ(on_mesh->surface, 0);
  EXPECT_NEAR(on_mesh->point.z, 0, 1e-12);
  const auto on_plane = slide_point(g.scene, g.camera, d.x, d.y, plane);
  ASSERT_TRUE(on_plane);
  EXPECT_NEAR(on_plane->point.z, 0.5, 1e-12);
  EXPECT_FALSE(slide_point(g.scene, g.camera, 1, 1, 0)) << "off the grid";
  EXPECT_FALSE(slide_point(g.scene, g.camera, d.x, d.y, kViewPlane));
}

}  // namespace
}  // namespace sketch
