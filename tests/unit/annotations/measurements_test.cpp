// SPDX-License-Identifier: BSD-3-Clause
// The measurements table: lengths, chords, distances, angles, enclosed areas; and its CSV.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "../strokes/strokes_test_support.h"
#include "sketch/annotations/measurements.h"
#include "sketch/mesh/off_file.h"

namespace sketch {
namespace {

SurfaceHit on_plane(Vec3d p) {
  SurfaceHit h;
  h.surface = 0;
  h.point = p;
  h.normal = {0, 0, 1};
  return h;
}

Markup markup(MarkupKind kind, std::vector<Vec3d> points) {
  Markup m;
  m.kind = kind;
  for (const Vec3d& p : points)
    m.points.push_back({"", on_plane(p)});
  return m;
}

const Measurement& row(const std::vector<Measurement>& rows, int id) {
  for (const Measurement& r : rows)
    if (r.id == id) return r;
  throw std::runtime_error("no row " + std::to_string(id));
}

TEST(Measurements, LinesAnglesAndLandmarks) {
  Document d;
  d.planes.push_back({DrawingPlane{}, nullptr});
  d.markups.push_back(markup(MarkupKind::line, {{0, 0, 0}, {3, 4, 0}}));
  d.markups.push_back(markup(MarkupKind::angle, {{1, 0, 0}, {0, 0, 0}, {0, 1, 0}}));
  d.markups.push_back(markup(MarkupKind::angle, {{2, 0, 0}, {0, 0, 0}, {1, std::sqrt(3.0), 0}}));
  d.markups.push_back(markup(MarkupKind::angle, {{1, 0, 0}, {0, 0, 0}, {-1, 1e-9, 0}}));
  d.markups.push_back(markup(MarkupKind::landmarks, {{1, 2, 0}, {-1, 0.5, 0}}));
  d.markups.back().points.push_back({"skipped", std::nullopt});
  number_annotations(d);
  const auto rows = measure_document(d);
  ASSERT_EQ(rows.size(), 5u);
  EXPECT_EQ(row(rows, 1).kind, "line");
  EXPECT_DOUBLE_EQ(*row(rows, 1).length, 5);
  EXPECT_DOUBLE_EQ(*row(rows, 1).chord, 5);
  EXPECT_FALSE(row(rows, 1).area);
  EXPECT_NEAR(*row(rows, 2).angle_deg, 90, 1e-12);
  EXPECT_NEAR(*row(rows, 3).angle_deg, 60, 1e-12);
  EXPECT_NEAR(*row(rows, 4).angle_deg, 180, 1e-6);
  EXPECT_EQ(row(rows, 5).kind, "landmark");
  EXPECT_EQ(row(rows, 5).positions.size(), 2u);  // the skipped point has no position
  EXPECT_EQ(row(rows, 5).normals[1], (Vec3d{0, 0, 1}));
}

TEST(Measurements, SurfaceLengthOfLinesAndOpenCurvesOnOneMesh) {
  // A stand-in for the exact geodesic: a known number per pair of triangles, nothing for a
  // pair on triangle 9; what it is asked for is recorded.
  std::vector<std::pair<std::int64_t, std::int64_t>> asked;
  const SurfaceDistance along = [&](const SurfaceHit& a, const SurfaceHit& b) {
    asked.push_back({a.triangle, b.triangle});
    return b.triangle == 9 ? std::nullopt : std::optional<double>(10.0 * a.triangle + b.triangle);
  };
  const auto on_mesh = [](Vec3d p, std::int64_t triangle, int surface = 1) {
    SurfaceHit h = on_plane(p);
    h.surface = surface;
    h.triangle = triangle;
    return h;
  };
  Document d;
  Markup line = markup(MarkupKind::line, {{0, 0, 0}, {3, 4, 0}});
  line.points[0].position = on_mesh({0, 0, 0}, 2);
  line.points[1].position = on_mesh({3, 4, 0}, 5);
  d.markups.push_back(line);
  Markup unreachable = line;
  unreachable.points[1].position = on_mesh({3, 4, 0}, 9);
  d.markups.push_back(unreachable);
  Markup across = line;  // ends on two different meshes
  across.points[1].position = on_mesh({3, 4, 0}, 5, 2);
  d.markups.push_back(across);
  d.markups.push_back(markup(MarkupKind::line, {{0, 0, 0}, {1, 0, 0}}));  // on a plane
  SurfaceCurve open;
  open.path.points = {on_mesh({0, 0, 0}, 3), on_mesh({1, 0, 0}, 3), on_mesh({1, 1, 0}, 4)};
  d.curves.push_back(open);
  SurfaceCurve closed = open;
  closed.path.closed = true;
  d.curves.push_back(closed);
  number_annotations(d);
  const auto rows = measure_document(d, nullptr, nullptr, along);
  const auto id_of = [&](const Markup& m) { return m.info.id; };
  EXPECT_EQ(*row(rows, id_of(d.markups[0])).surface_length, 25);
  EXPECT_DOUBLE_EQ(*row(rows, id_of(d.markups[0])).chord, 5);
  EXPECT_FALSE(row(rows, id_of(d.markups[1])).surface_length);
  EXPECT_EQ(row(rows, id_of(d.markups[1])).note, "no path along the surface joins the ends");
  EXPECT_FALSE(row(rows, id_of(d.markups[2])).surface_length);
  EXPECT_FALSE(row(rows, id_of(d.markups[3])).surface_length);
  EXPECT_EQ(*row(rows, d.curves[0].info.id).surface_length, 34);
  EXPECT_FALSE(row(rows, d.curves[1].info.id).surface_length);
  // Only the pairs on one mesh were asked about.
  EXPECT_EQ(asked, (std::vector<std::pair<std::int64_t, std::int64_t>>{{3, 4}, {2, 5}, {2, 9}}));
  // Without the function nothing is asked and nothing is filled.
  EXPECT_FALSE(measure_document(d)[0].surface_length);
  // A NaN answer is "not known yet": no length, and a note that says so, not "no path".
  const SurfaceDistance later = [](const SurfaceHit&, const SurfaceHit&) {
    return std::optional<double>(std::nan(""));
  };
  const Measurement pending =
      row(measure_document(d, nullptr, nullptr, later), id_of(d.markups[0]));
  EXPECT_FALSE(pending.surface_length);
  EXPECT_EQ(pending.note, kSurfaceLengthPending);
}

TEST(Measurements, AnIncompleteLineHasNoLength) {
  Document d;
  Markup m = markup(MarkupKind::line, {{0, 0, 0}, {1, 0, 0}});
  m.points[1].position.reset();
  d.markups.push_back(m);
  number_annotations(d);
  const auto rows = measure_document(d);
  EXPECT_FALSE(rows[0].length);
  EXPECT_EQ(rows[0].note, "not every point is placed");
}

TEST(Measurements, CsvHasOneRowPerAnnotationAndEmptyFieldsWhereUndefined) {
  Document d;
  d.markups.push_back(markup(MarkupKind::line, {{0, 0, 0}, {3, 4, 0}}));
  d.markups.back().info.label = "width, \"max\"";
  d.markups.back().info.category = "bone";
  d.markups.push_back(markup(MarkupKind::landmarks, {{0.5, -2, 1e-3}}));
  number_annotations(d);
  std::ostringstream out;
  write_measurements_csv(measure_document(d), out);
  EXPECT_EQ(out.str(),
            "id,kind,label,category,length,surface_length,chord,area,perimeter,angle,points\n"
            "1,line,\"width, \"\"max\"\"\",\"bone\",5,,5,,,,\"0 0 0;3 4 0\"\n"
            "2,landmark,\"\",\"\",,,,,,,\"0.5 -2 0.001\"\n");
}

/// A closed curve on a flat grid: its area is the polygon's, its perimeter the polygon's.
TEST(Measurements, ClosedCurveOnAMeshHasItsEnclosedArea) {
  Document d;
  d.meshes.push_back({"grid.off", AffineTransform::identity(), "", nullptr});
  const auto grid = testing::grid_mesh(20, 1);
  const Scene scene = make_scene(d, {grid});
  // A 0.8 x 0.5 rectangle, corners off the grid lines, walked straight along the surface.
  const Vec3d corners[4] = {{-0.43, -0.21, 0}, {0.37, -0.21, 0}, {0.37, 0.29, 0}, {-0.43, 0.29, 0}};
  SurfaceCurve c;
  for (int k = 0; k < 4; ++k) {
    const auto a = scene.snap(corners[k]), b = scene.snap(corners[(k + 1) % 4]);
    ASSERT_TRUE(a && b);
    const auto walk = walk_between(scene, a->hit, b->hit, a->hit.point,
                                   cross(b->hit.point - a->hit.point, {0, 0, 1}));
    c.path.points.insert(c.path.points.end(), walk.begin(), walk.end() - 1);
  }
  c.path.closed = true;
  c.region = RegionSide{};
  d.curves.push_back(c);
  number_annotations(d);
  const Measurement with = measure_document(d, &scene)[0];
  EXPECT_EQ(with.kind, "closed");
  ASSERT_TRUE(with.area) << with.note;
  EXPECT_NEAR(*with.area, 0.8 * 0.5, 1e-12);
  EXPECT_NEAR(*with.perimeter, 2 * (0.8 + 0.5), 1e-12);
  EXPECT_NEAR(*with.length, 2 * (0.8 + 0.5), 1e-12);
  // Without the mesh there is no area, and the row says why.
  const Measurement without = measure_document(d)[0];
  EXPECT_FALSE(without.area);
  EXPECT_NE(without.note.find("needs the mesh"), std::string::npos);
}

/// The cache cuts a region once, and again only when what it depends on changes.
TEST(Measurements, RegionCacheCutsOnceAndAgainWhenTheMeshMoves) {
  Document d;
  d.meshes.push_back({"grid.off", AffineTransform::identity(), "", nullptr});
  Scene scene = make_scene(d, {testing::grid_mesh(20, 1)});
  SurfaceCurve c;
  const Vec3d corners[3] = {{-0.43, -0.21, 0}, {0.37, -0.21, 0}, {0.37, 0.29, 0}};
  for (int k = 0; k < 3; ++k) {
    const auto a = scene.snap(corners[k]), b = scene.snap(corners[(k + 1) % 3]);
    const auto walk = walk_between(scene, a->hit, b->hit, a->hit.point,
                                   cross(b->hit.point - a->hit.point, {0, 0, 1}));
    c.path.points.insert(c.path.points.end(), walk.begin(), walk.end() - 1);
  }
  c.path.closed = true;
  RegionCache cache;
  const double area = cache.area(scene, c.path, {});
  EXPECT_NEAR(area, 0.5 * 0.8 * 0.5, 1e-12);
  EXPECT_EQ(cache.area(scene, c.path, {}), area);
  EXPECT_EQ(cache.size(), 1u);
  // Moved and scaled by 2: a new region, four times the area.
  scene.set_transform(0, AffineTransform::scaling(2));
  EXPECT_NEAR(cache.area(scene, c.path, {}), 4 * area, 1e-12);
  EXPECT_EQ(cache.size(), 2u);
  // A path that is not closed: the error, cut once and given again.
  SurfaceCurve open = c;
  open.path.closed = false;
  EXPECT_THROW(cache.area(scene, open.path, {}), RegionError);
  EXPECT_THROW(cache.area(scene, open.path, {}), RegionError);
  EXPECT_EQ(cache.size(), 3u);
  // measure_document with the cache gives what it gives without.
  d.curves.push_back(c);
  number_annotations(d);
  EXPECT_EQ(*measure_document(d, &scene, &cache)[0].area, *measure_document(d, &scene)[0].area);
}

/// A version-1 document stores no bound polyline: measuring with the mesh traces it, and its
/// length along the sphere is close to the smooth curve's.
TEST(Measurements, Version1StrokesAreTracedOnTheMesh) {
  Document d = load_document(SKETCH_TEST_DATA "/documents/version1_loop.sketch.json");
  auto sphere = std::make_shared<const TriangleMesh>(read_off_file(d.meshes[0].path.string()));
  const Scene scene = make_scene(d, {sphere});
  ASSERT_TRUE(d.strokes[0].paths.empty());
  const Measurement m = measure_document(d, &scene)[0];
  EXPECT_EQ(m.kind, "curve");
  ASSERT_TRUE(m.length);
  EXPECT_GT(m.point_count, d.strokes[0].stroke.samples.size());  // edge crossings added
  EXPECT_NEAR(*m.length, d.strokes[0].length(), 0.02 * d.strokes[0].length());
  EXPECT_GT(*m.length, 10 * *m.chord);  // a loop: its ends are close
}

}  // namespace
}  // namespace sketch
