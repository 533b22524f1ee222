// SPDX-License-Identifier: BSD-3-Clause
// Exchange with 3D Slicer (.mrk.json), MeshLab (.pp) and W3C Web Annotation (.wadm.jsonld).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <fstream>
#include <numbers>
#include <sstream>
#include <string>

#include "markups_test_support.h"
#include "sketch/annotations/measurements.h"
#include "sketch/document/exports.h"
#include "sketch/document/interop.h"
#include "sketch/strokes/drawn_stroke.h"

namespace sketch {
namespace {

using nlohmann::json;
using testing::ScratchFolder;
using testing::SphereWorld;

/// A stroke drawn across the sphere from a camera above it, with its bound polyline.
DrawnStroke drawn_across(const Scene& scene) {
  Stroke s;
  s.camera.position = {0, 0, 5};
  s.camera.focal_point = {0, 0, 0};
  s.camera.view_up = {0, 1, 0};
  s.camera.viewport_width = 400;
  s.camera.viewport_height = 300;
  for (int i = 0; i <= 40; ++i)
    s.samples.push_back({200.0 + 2.5 * i, 140.0 + 0.5 * i, 1.0, 0, 0, 0.001 * i});
  DrawnStroke d = draw_stroke(scene, s);
  if (d.paths.empty())  // draw_stroke may trace them itself
    for (const StrokePiece& piece : d.projection.pieces)
      d.paths.push_back(trace_piece(scene, d.projection, piece, d.stroke.camera));
  d.info = {2, "drawn", "bone", "", {"pen"}};
  return d;
}

std::string markups_text(const Document& d, const ExportOptions& options = {}) {
  std::ostringstream out;
  write_markups(d, out, options);
  return out.str();
}

std::string document_text(const Document& d) {
  return document_to_json(d, "/");
}

TEST(Markups, ExportFollowsSlicersSchema) {
  ScratchFolder folder;
  SphereWorld w(folder);
  const DrawnStroke stroke = drawn_across(w.scene);
  ASSERT_EQ(stroke.paths.size(), 1u);
  Document d = w.annotated(&stroke);
  const json m = json::parse(markups_text(d));
  const auto problems = testing::slicer_schema_problems(m);
  EXPECT_TRUE(problems.empty()) << problems.front();
  ASSERT_EQ(m["markups"].size(), 6u);
  // In id order: stroke 2, landmarks 3, line 5, angle 6, curve 7, closed curve 9.
  const char* types[] = {"Curve", "Fiducial", "Line", "Angle", "Curve", "ClosedCurve"};
  const int ids[] = {2, 3, 5, 6, 7, 9};
  for (std::size_t i = 0; i < 6; ++i) {
    EXPECT_EQ(m["markups"][i]["type"], types[i]) << i;
    EXPECT_EQ(m["markups"][i]["sketch3d"]["id"], ids[i]) << i;
    EXPECT_EQ(m["markups"][i]["coordinateSystem"], "LPS");
    EXPECT_EQ(m["markups"][i]["coordinateUnits"], "mm");
  }
  const json& lm = m["markups"][1];
  EXPECT_EQ(lm["name"], "skull");
  ASSERT_EQ(lm["controlPoints"].size(), 3u);
  EXPECT_EQ(lm["controlPoints"][0]["label"], "nasion");
  EXPECT_EQ(lm["controlPoints"][1]["positionStatus"], "undefined");
  EXPECT_FALSE(lm["controlPoints"][1].contains("position"));
  EXPECT_EQ(lm["controlPoints"][2]["positionStatus"], "defined");
  EXPECT_EQ(lm["sketch3d"]["category"], "bone");
  EXPECT_EQ(lm["sketch3d"]["tags"], json::array({"template", "left"}));
  EXPECT_EQ(lm["sketch3d"]["mesh_hashes"]["0"], "fnv1a64:00000000deadbeef");
  EXPECT_TRUE(lm["sketch3d"]["attachments"][1].is_null());
  // Curve points are the bound polyline; measurements as Slicer names them.
  const json& ring = m["markups"][5];
  EXPECT_EQ(ring["controlPoints"].size(), d.curves[1].path.points.size());
  EXPECT_DOUBLE_EQ(ring["measurements"][0]["value"].get<double>(), d.curves[1].path.length());
  EXPECT_EQ(ring["measurements"][0]["name"], "length");
  EXPECT_EQ(m["markups"][0]["controlPoints"].size(), stroke.paths[0].points.size());
  const json& line = m["markups"][2];
  EXPECT_DOUBLE_EQ(
      line["measurements"][0]["value"].get<double>(),
      length(d.markups[1].points[1].position->point - d.markups[1].points[0].position->point));
  EXPECT_EQ(m["markups"][3]["measurements"][0]["name"], "angle");
  // The checker catches what the schema refuses.
  json bad = m;
  bad["markups"][1]["controlPoints"][1]["position"] = "";  // what Slicer itself writes
  bad["markups"][2]["type"] = "OpenCurve";
  bad["markups"][3]["extra"] = 1;
  EXPECT_EQ(testing::slicer_schema_problems(bad).size(), 3u);
  // RAS declared; another unit is written as mm, the true one kept in the extension.
  ExportOptions ras;
  ras.markups_coordinate_system = "RAS";
  d.unit = "cm";
  const json r = json::parse(markups_text(d, ras));
  EXPECT_TRUE(testing::slicer_schema_problems(r).empty());
  EXPECT_EQ(r["markups"][0]["coordinateSystem"], "RAS");
  EXPECT_EQ(r["markups"][0]["coordinateUnits"], "mm");
  EXPECT_EQ(r["markups"][0]["sketch3d"]["unit"], "cm");
  d.unit = "um";
  EXPECT_EQ(json::parse(markups_text(d))["markups"][0]["coordinateUnits"], "um");
}

TEST(Markups, OwnExportReadsBackLosslessly) {
  ScratchFolder folder;
  SphereWorld w(folder);
  const DrawnStroke stroke = drawn_across(w.scene);
  const Document d = w.annotated(&stroke);
  const std::string text = markups_text(d);
  Document back = w.empty;
  const ImportReport report = import_markups_text(back, w.scene, text, "own.mrk.json");
  EXPECT_EQ(report.ids, (std::vector<int>{2, 3, 5, 6, 7, 9}));
  EXPECT_EQ(report.snapped, 0u);
  EXPECT_EQ(report.kept, report.points.size());
  EXPECT_EQ(report.undefined, 1u);
  EXPECT_EQ(back.categories, d.categories);
  EXPECT_EQ(back.next_id, 10);
  ASSERT_EQ(back.markups.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(back.markups[i].info, d.markups[i].info) << i;
    EXPECT_EQ(back.markups[i].kind, d.markups[i].kind) << i;
    EXPECT_EQ(back.markups[i].points, d.markups[i].points) << i;  // exact, bindings too
    EXPECT_EQ(back.markups[i].color, d.markups[i].color) << i;
  }
  // The drawn stroke comes back as a curve (a markups file has no pen samples).
  ASSERT_EQ(back.curves.size(), 3u);
  EXPECT_EQ(back.curves[0].info, stroke.info);
  EXPECT_EQ(back.curves[0].origin, "drawn");
  EXPECT_EQ(back.curves[0].path, stroke.paths[0]);
  EXPECT_EQ(back.curves[0].color, stroke.color);
  for (std::size_t i = 0; i < 2; ++i) {
    const SurfaceCurve &a = back.curves[i + 1], &b = d.curves[i];
    EXPECT_EQ(a.info, b.info) << i;
    EXPECT_EQ(a.origin, b.origin) << i;
    EXPECT_EQ(a.color, b.color) << i;
    EXPECT_EQ(a.path, b.path) << i;
    EXPECT_EQ(a.region, b.region) << i;
  }
  // And its export is the same file.
  EXPECT_EQ(markups_text(back), text);
  // Into a document that used those ids: new ids, categories not repeated.
  Document again = d;
  const ImportReport second = import_markups_text(again, w.scene, text, "own.mrk.json");
  EXPECT_EQ(second.ids, (std::vector<int>{10, 11, 12, 13, 14, 15}));
  EXPECT_EQ(again.categories.size(), 2u);
  EXPECT_EQ(again.next_id, 16);
}

TEST(Markups, BindingsOfAnotherMeshAreSnappedAgain) {
  ScratchFolder folder;
  SphereWorld w(folder);
  const Document d = w.annotated(nullptr);
  Document other = w.empty;
  other.meshes[0].hash = "fnv1a64:0000000000000001";  // the mesh file changed
  const ImportReport report = import_markups_text(other, w.scene, markups_text(d), "own.mrk.json");
  EXPECT_EQ(report.kept, 0u);
  EXPECT_EQ(report.snapped, report.points.size());
  EXPECT_LT(report.max_residual, 1e-9);
  EXPECT_EQ(report.flagged, 0u);
  ASSERT_EQ(other.markups.size(), 3u);
  const SurfaceHit& a = *other.markups[0].points[0].position;
  const SurfaceHit& b = *d.markups[0].points[0].position;
  EXPECT_EQ(a.surface, 0);
  EXPECT_EQ(a.triangle, b.triangle);
  EXPECT_LT(length(a.point - b.point), 1e-12);
  EXPECT_EQ(other.markups[0].info, d.markups[0].info);
}

/// A file as Slicer writes it, in RAS, of points given in our (LPS) world.
std::string slicer_file(const std::vector<std::pair<std::string, std::vector<Vec3d>>>& markups) {
  json list = json::array();
  for (const auto& [type, points] : markups) {
    json cps = json::array();
    for (std::size_t i = 0; i < points.size(); ++i)
      cps.push_back({{"id", std::to_string(i + 1)},
                     {"label", "P-" + std::to_string(i + 1)},
                     {"position", {-points[i].x, -points[i].y, points[i].z}},  // LPS -> RAS
                     {"positionStatus", "defined"}});
    list.push_back({{"type", type},
                    {"name", type + " from Slicer"},
                    {"coordinateSystem", "RAS"},
                    {"coordinateUnits", "mm"},
                    {"controlPoints", cps},
                    {"measurements", json::array()},
                    {"display", {{"color", {0.4, 1.0, 1.0}}}}});
  }
  return json{{"@schema",
               "https://raw.githubusercontent.com/slicer/slicer/master/Modules/Loadable/Markups/"
               "Resources/Schema/markups-schema-v1.0.3.json#"},
              {"markups", list}}
      .dump(1);
}

TEST(Markups, SlicerFileInRasSnapsOntoTheSphere) {
  ScratchFolder folder;
  SphereWorld w(folder);
  const Vec3d far = testing::kCentre + Vec3d{0, 0, 11};  // 10 from the sphere's pole
  std::vector<Vec3d> exact;  // on the true sphere, off its triangles (snapped onto edges)
  for (int i = 0; i < 5; ++i)
    exact.push_back(testing::kCentre + Vec3d{std::sin(1.0) * std::cos(0.4 * i),
                                             std::sin(1.0) * std::sin(0.4 * i), std::cos(1.0)});
  const std::string text = slicer_file(
      {{"Fiducial", {w.centroid(40), far, w.centroid(100)}},
       {"Line", {w.centroid(7), w.centroid(300)}},
       {"Curve", {w.centroid(70), w.centroid(80), w.centroid(90)}},
       {"ClosedCurve", {w.centroid(200), w.centroid(212), w.centroid(226), w.centroid(236)}},
       {"Curve", exact},
       {"Plane", {}}});
  Document d = w.empty;
  d.next_id = 4;
  ImportOptions options;
  options.max_distance = 0.5;
  const ImportReport r = import_markups_text(d, w.scene, text, "slicer.mrk.json", options);
  EXPECT_EQ(r.ids, (std::vector<int>{4, 5, 6, 7, 8}));
  EXPECT_EQ(r.snapped, 17u);
  EXPECT_EQ(r.flagged, 1u);
  EXPECT_NEAR(r.max_residual, 10.0, 1e-5);
  EXPECT_LT(r.median_residual, 1e-9);
  ASSERT_EQ(r.points.size(), 17u);
  for (const ImportedPoint& p : r.points) {
    ASSERT_TRUE(p.residual);
    if (p.flagged) {
      EXPECT_EQ(p.index, 1u);
      EXPECT_EQ(p.annotation, 4);
    } else if (p.annotation != 8) {
      EXPECT_LT(*p.residual, 1e-9) << p.label << " " << p.index;
    }
  }
  EXPECT_NE(r.summary().find("1 flagged"), std::string::npos) << r.summary();
  EXPECT_NE(r.summary().find("Plane markups are not imported"), std::string::npos);
  ASSERT_EQ(d.markups.size(), 2u);
  const Markup& f = d.markups[0];
  EXPECT_EQ(f.kind, MarkupKind::landmarks);
  EXPECT_EQ(f.info.label, "Fiducial from Slicer");
  EXPECT_EQ(f.points[0].name, "P-1");
  EXPECT_EQ(f.points[0].position->surface, 0);
  EXPECT_EQ(f.points[0].position->triangle, 40);
  EXPECT_LT(length(f.points[0].position->point - w.centroid(40)), 1e-9);
  // The flagged point keeps its place, unbound.
  EXPECT_EQ(f.points[1].position->surface, kViewPlane);
  EXPECT_EQ(f.points[1].position->point, far);
  EXPECT_EQ(d.markups[1].kind, MarkupKind::line);
  EXPECT_EQ(d.markups[1].points[1].position->triangle, 300);
  // Curves are walked along the mesh between their snapped points.
  ASSERT_EQ(d.curves.size(), 3u);
  EXPECT_EQ(d.curves[0].origin, "imported");
  EXPECT_FALSE(d.curves[0].path.closed);
  EXPECT_TRUE(d.curves[1].path.closed);
  for (const SurfaceCurve& c : d.curves) {
    EXPECT_GT(c.path.points.size(), 5u);
    for (const SurfaceHit& h : c.path.points)
      EXPECT_EQ(h.surface, 0);
  }
  EXPECT_EQ(d.curves[0].path.points.front().triangle, 70);
  EXPECT_EQ(d.curves[0].path.points.back().triangle, 90);
  // The short way between the points (not round the sphere), and a path that stays on the
  // surface (consecutive points share a triangle).
  const double chords =
      length(w.centroid(80) - w.centroid(70)) + length(w.centroid(90) - w.centroid(80));
  EXPECT_LT(d.curves[0].path.length(), 1.1 * chords);
  EXPECT_LT(d.curves[1].path.length(), 2 * std::numbers::pi * 0.9);
  double exact_chords = 0;
  for (std::size_t i = 1; i < exact.size(); ++i)
    exact_chords += length(exact[i] - exact[i - 1]);
  EXPECT_LT(d.curves[2].path.length(), 1.1 * exact_chords);
  for (const std::string& note : r.notes)
    EXPECT_EQ(note.find("straight"), std::string::npos) << note;
  for (const Measurement& row : measure_document(d, &w.scene))
    EXPECT_EQ(row.note.find("share no triangle"), std::string::npos) << row.id << ": " << row.note;
  // Read as if our world were RAS, nothing is flipped: the points are far off the sphere.
  Document unflipped = w.empty;
  options.world_coordinate_system = "RAS";
  options.max_distance.reset();
  const ImportReport u = import_markups_text(unflipped, w.scene, text, "slicer.mrk.json", options);
  EXPECT_GT(u.median_residual, 0.1);
  EXPECT_NEAR(u.max_distance, 0.01 * std::sqrt(12.0), 1e-6);  // 1% of the bounds' diagonal
}

TEST(Markups, MalformedFileNamesThePlaceAndChangesNothing) {
  ScratchFolder folder;
  SphereWorld w(folder);
  Document d = w.annotated(nullptr);
  const std::string before = document_text(d);
  json file = json::parse(slicer_file(
      {{"Fiducial", {w.centroid(1)}}, {"Curve", {w.centroid(2), w.centroid(3), w.centroid(4)}}}));
  auto fails = [&](const json& f, const std::string& place, const std::string& what) {
    try {
      import_markups_text(d, w.scene, f.dump(), "bad.mrk.json");
      ADD_FAILURE() << "no error for " << place;
    } catch (const ParseError& e) {
      EXPECT_EQ(e.file(), "bad.mrk.json");
      EXPECT_EQ(e.json_path(), place) << e.what();
      EXPECT_NE(e.message().find(what), std::string::npos) << e.what();
    }
    EXPECT_EQ(document_text(d), before);
  };
  json bad = file;
  bad["markups"][1]["controlPoints"][2]["position"] = {1, 2};
  fails(bad, "markups[1].controlPoints[2].position", "expected 3 numbers");
  bad = file;
  bad["markups"][1]["type"] = "OpenCurve";
  fails(bad, "markups[1].type", "unknown markup type");
  bad = file;
  bad["markups"][0]["coordinateSystem"] = "XYZ";
  fails(bad, "markups[0].coordinateSystem", "LPS");
  bad = file;
  bad["markups"][0]["controlPoints"][0]["positionStatus"] = "maybe";
  fails(bad, "markups[0].controlPoints[0].positionStatus", "undefined");
  bad = json::parse(markups_text(d));
  bad["markups"][0]["sketch3d"]["attachments"][0] = {0, 1};
  fails(bad, "markups[0].sketch3d.attachments[0]", "4 elements");
  bad = file;
  bad.erase("markups");
  fails(bad, "", "missing \"markups\"");
  EXPECT_THROW(import_markups_text(d, w.scene, "{\"markups\": [", "cut.mrk.json"), ParseError);
  EXPECT_THROW(import_markups(d, w.scene, folder.file("none.mrk.json").string()), ParseError);
  EXPECT_EQ(document_text(d), before);
}

TEST(PickPoints, RoundTripKeepsNamesPositionsAndSkippedPoints) {
  ScratchFolder folder;
  SphereWorld w(folder);
  Document d = w.empty;
  Document annotated = w.annotated(nullptr);
  d.markups = {annotated.markups[0]};
  std::ostringstream out;
  write_pickpoints(d, out);
  const std::string text = out.str();
  EXPECT_NE(text.find("<DataFileName name=\"sphere.ply\"/>"), std::string::npos) << text;
  EXPECT_NE(text.find("active=\"0\" name=\"skipped\""), std::string::npos) << text;
  Document back = w.empty;
  const ImportReport r = import_pickpoints_text(back, w.scene, text, "/tmp/skull.pp");
  EXPECT_EQ(r.undefined, 1u);
  EXPECT_LT(r.max_residual, 1e-9);
  ASSERT_EQ(back.markups.size(), 1u);
  const Markup& m = back.markups[0];
  EXPECT_EQ(m.info.label, "skull");  // the template name
  EXPECT_EQ(m.kind, MarkupKind::landmarks);
  ASSERT_EQ(m.points.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    const ControlPoint &a = m.points[i], &b = d.markups[0].points[i];
    EXPECT_EQ(a.name, b.name);
    ASSERT_EQ(a.position.has_value(), b.position.has_value()) << i;
    if (!a.position) continue;
    EXPECT_LT(length(a.position->point - b.position->point), 1e-12);
    EXPECT_EQ(a.position->triangle, b.position->triangle);
  }
  // As MeshLab writes it: spaces around '=', entities, comments, attributes in any order.
  const std::string meshlab =
      "<?xml version=\"1.0\"?>\n<!DOCTYPE PickedPoints>\n<PickedPoints>\n"
      " <DocumentData>\n  <DateTime time=\"10:00:00\" date=\"2024-01-02\"/>\n"
      "  <User name=\"me\"/>\n  <DataFileName name=\"sphere.ply\"/>\n"
      "  <templateName name=\"\"/>\n </DocumentData>\n <!-- picked -->\n"
      " <point y = \"0.25\" x=\"0.5\" active=\"1\" z=\"1\" name=\"top &amp; pole\"/>\n"
      " <point name=\"far\" x=\"3\" y=\"0\" z=\"0\" active=\"1\"></point>\n</PickedPoints>\n";
  Document mine = w.empty;
  ImportOptions options;
  options.max_distance = 0.1;
  const ImportReport m2 = import_pickpoints_text(mine, w.scene, meshlab, "picked.pp", options);
  EXPECT_EQ(m2.flagged, 1u);
  ASSERT_EQ(mine.markups.size(), 1u);
  EXPECT_EQ(mine.markups[0].info.label, "picked");
  EXPECT_EQ(mine.markups[0].points[0].name, "top & pole");
  EXPECT_EQ(mine.markups[0].points[0].position->surface, 0);
  EXPECT_EQ(mine.markups[0].points[1].position->surface, kViewPlane);
  // Malformed: the line is named, nothing changes.
  const std::string before = document_text(mine);
  auto fails = [&](const std::string& t, std::size_t line, const std::string& what) {
    try {
      import_pickpoints_text(mine, w.scene, t, "bad.pp");
      ADD_FAILURE() << "no error for " << what;
    } catch (const ParseError& e) {
      EXPECT_EQ(e.line(), line) << e.what();
      EXPECT_NE(e.message().find(what), std::string::npos) << e.what();
    }
    EXPECT_EQ(document_text(mine), before);
  };
  fails("<PickedPoints>\n<point x=\"1\" y=\"2\" z=\"oops\"/>\n</PickedPoints>", 2,
        "attribute z: expected a number");
  fails("<PickedPoints>\n<point x=\"1\" y=\"2\"/>\n</PickedPoints>", 2, "missing attribute z");
  fails("<PickedPoints>\n<point x=\"1\" y=\"2\" z=\"3\">\n</PickedPoint>", 3, "closes");
  fails("<Other/>", 1, "not a PickPoints file");
}

TEST(WebAnnotation, CollectionOfAnnotationsWithPointSelectors) {
  ScratchFolder folder;
  SphereWorld w(folder);
  const Document d = w.annotated(nullptr);
  std::ostringstream out;
  write_web_annotations(d, out);
  const json c = json::parse(out.str());
  ASSERT_TRUE(c["@context"].is_array());
  EXPECT_EQ(c["@context"][0], "http://www.w3.org/ns/anno.jsonld");
  EXPECT_EQ(c["@context"][1]["sketch3d"], "urn:sketch3d:vocab:");
  EXPECT_EQ(c["type"], "AnnotationCollection");
  EXPECT_EQ(c["total"], 5);
  const json& items = c["first"]["items"];
  EXPECT_EQ(c["first"]["type"], "AnnotationPage");
  ASSERT_EQ(items.size(), 5u);
  std::set<std::string> ids;
  for (const json& a : items) {
    EXPECT_EQ(a["type"], "Annotation");
    ids.insert(a["id"].get<std::string>());
    EXPECT_EQ(a["target"]["type"], "SpecificResource");
    EXPECT_EQ(a["target"]["source"]["id"], "sphere.ply");
    EXPECT_EQ(a["target"]["source"].value("sketch3d:contentHash", ""), "fnv1a64:00000000deadbeef");
    EXPECT_EQ(a["target"]["selector"]["type"], "sketch3d:PointSelector");
    EXPECT_EQ(a["target"]["selector"]["sketch3d:unit"], "mm");
    for (const json& b : a.value("body", json::array())) {
      EXPECT_EQ(b["type"], "TextualBody");
      EXPECT_TRUE(b["purpose"].is_string());
    }
  }
  EXPECT_EQ(ids.size(), 5u);
  const json& skull = items[0];
  EXPECT_EQ(skull["id"], "urn:sketch3d:annotation-3");
  EXPECT_EQ(skull["motivation"], "describing");
  const json expected_body = json::array({{{"type", "TextualBody"},
                                           {"value", "skull"},
                                           {"format", "text/plain"},
                                           {"purpose", "identifying"}},
                                          {{"type", "TextualBody"},
                                           {"value", "three landmarks"},
                                           {"format", "text/plain"},
                                           {"purpose", "describing"}},
                                          {{"type", "TextualBody"},
                                           {"value", "bone"},
                                           {"format", "text/plain"},
                                           {"purpose", "classifying"}},
                                          {{"type", "TextualBody"},
                                           {"value", "template"},
                                           {"format", "text/plain"},
                                           {"purpose", "tagging"}},
                                          {{"type", "TextualBody"},
                                           {"value", "left"},
                                           {"format", "text/plain"},
                                           {"purpose", "tagging"}}});
  EXPECT_EQ(skull["body"], expected_body);
  const json& sel = skull["target"]["selector"];
  EXPECT_EQ(sel["sketch3d:shape"], "landmarks");
  EXPECT_EQ(sel["sketch3d:names"], json::array({"nasion", "skipped", "gonion"}));
  ASSERT_EQ(sel["sketch3d:points"].size(), 3u);
  EXPECT_TRUE(sel["sketch3d:points"][1].is_null());
  const Vec3d p = d.markups[0].points[0].position->point;
  EXPECT_EQ(sel["sketch3d:points"][0], json::array({p.x, p.y, p.z}));
  EXPECT_EQ(items[4]["target"]["selector"]["sketch3d:shape"], "closedCurve");
  EXPECT_EQ(items[4]["target"]["selector"]["sketch3d:points"].size(),
            d.curves[1].path.points.size());
}

TEST(WebAnnotation, FormatsAreNamedAndWrittenToFiles) {
  EXPECT_EQ(parse_export_format("pp"), ExportFormat::pp);
  EXPECT_EQ(parse_export_format("wadm.jsonld"), ExportFormat::wadm);
  EXPECT_EQ(export_format_of("a/b.pp"), ExportFormat::pp);
  EXPECT_EQ(export_format_of("a/b.wadm.jsonld"), ExportFormat::wadm);
  EXPECT_EQ(export_format_of("a/b.mrk.json"), ExportFormat::markups);
  ScratchFolder folder;
  SphereWorld w(folder);
  const Document d = w.annotated(nullptr);
  for (const char* name : {"out.pp", "out.wadm.jsonld", "out.mrk.json"}) {
    const std::string path = folder.file(name).string();
    export_document(d, path, export_format_of(path));
    std::ifstream in(path);
    std::stringstream text;
    text << in.rdbuf();
    EXPECT_GT(text.str().size(), 100u) << name;
  }
  // The written .mrk.json and .pp read back through import_annotations.
  Document back = w.empty;
  EXPECT_EQ(import_annotations(back, w.scene, folder.file("out.mrk.json").string()).ids.size(), 5u);
  EXPECT_EQ(import_annotations(back, w.scene, folder.file("out.pp").string()).ids.size(), 1u);
}

}  // namespace
}  // namespace sketch
