// SPDX-License-Identifier: BSD-3-Clause
// Moving a drawn curve's knot on the surface: the knot lands where it was moved, its handles
// follow, the other knots stay, and the bound polyline made again stays on the mesh.
#include "sketch/editing/knot_editing.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "../annotations/surface_path_test_support.h"
#include "../test_meshes.h"

namespace sketch {
namespace {

using path_testing::in_triangle;

Camera front() {
  Camera c;
  c.position = {0, 0, 5};
  c.focal_point = {0, 0, 0};
  c.viewport_width = 400;
  c.viewport_height = 300;
  return c;
}

/// A wave drawn across the front of the unit sphere (or on a plane at z = 0.5).
DrawnStroke wave_on(const Scene& scene) {
  Stroke s;
  s.camera = front();
  s.settings.placement = Placement::meshes_then_plane;
  for (int i = 0; i < 80; ++i) {
    const double t = i / 79.0;
    s.samples.push_back({140 + 120 * t, 150 + 25 * std::sin(6 * t), 0.6, 0, 0, 0.01 * i});
  }
  return draw_stroke(scene, s);
}

/// Distance from p to the mesh: the scene's exact closest point through its BVH (validated
/// against CGAL elsewhere).
double distance_to_mesh(const Scene& scene, const Vec3d& p) {
  const auto s = scene.snap(p);
  return s ? s->residual : INFINITY;
}

TEST(KnotEditing, AMovedKnotStaysOnTheMeshAndTheOthersStay) {
  Scene scene;
  scene.add_mesh(std::make_shared<TriangleMesh>(testing::uv_sphere(96, 192)));
  DrawnStroke drawn = wave_on(scene);
  ASSERT_EQ(drawn.paths.size(), 1u);
  const std::vector<Knot> before = knots(drawn);
  ASSERT_GE(before.size(), 3u);
  const std::size_t k = before.size() / 2;
  // The target: a point on the sphere a little above the knot, as a ray would hit it.
  const Vec3d aim = before[k].position + Vec3d{0.02, 0.12, 0};
  const auto target = scene.snap(aim);
  ASSERT_TRUE(target);
  const std::vector<FittedSegment> old_segments = drawn.curve.segments;
  move_knot(drawn, scene, k, target->hit);
  EXPECT_TRUE(drawn.edited);
  const std::vector<Knot> after = knots(drawn);
  ASSERT_EQ(after.size(), before.size());
  EXPECT_EQ(after[k].position, target->hit.point);
  for (std::size_t i = 0; i < after.size(); ++i)
    if (i != k) EXPECT_EQ(after[i].position, before[i].position) << "knot " << i;
  // The handles on either side moved with it, by the same offset.
  const Vec3d offset = target->hit.point - before[k].position;
  const std::size_t s = after[k].segment;
  EXPECT_LT(length(drawn.curve.segments[s].curve.p[1] - (old_segments[s].curve.p[1] + offset)),
            1e-12);
  EXPECT_LT(
      length(drawn.curve.segments[s - 1].curve.p[2] - (old_segments[s - 1].curve.p[2] + offset)),
      1e-12);
  // The bound polyline: on the mesh everywhere, consecutive points sharing a triangle, from
  // the first knot to the last, through the moved one.
  const SurfacePath& path = drawn.paths[0];
  ASSERT_GT(path.points.size(), 20u);
  const double diagonal = 2 * std::sqrt(3.0);
  bool through = false;
  for (std::size_t i = 0; i < path.points.size(); ++i) {
    const SurfaceHit& h = path.points[i];
    EXPECT_EQ(h.surface, 0);
    EXPECT_LE(distance_to_mesh(scene, h.point), 1e-5 * diagonal) << "point " << i;
    if (i + 1 < path.points.size())
      EXPECT_TRUE(in_triangle(scene, 0, path.points[i + 1].triangle, h.point, 1e-7)) << i;
    through = through || length(h.point - target->hit.point) < 1e-9;
  }
  EXPECT_TRUE(through);
  EXPECT_LT(length(path.points.front().point - before.front().position), 1e-6);
  EXPECT_LT(length(path.points.back().point - before.back().position), 1e-6);
  // Refitting keeps the edit.
  const Curve3D edited = drawn.curve;
  refit(drawn);
  EXPECT_EQ(drawn.curve, edited);
  reproject(drawn, scene);
  EXPECT_EQ(drawn.curve, edited);
}

TEST(KnotEditing, OnAPlaneTheCurveStaysInThePlane) {
  Scene scene;
  DrawingPlane plane;
  plane.point = {0, 0, 0.5};
  plane.normal = {0, 0, 1};
  scene.add_plane(plane);
  DrawnStroke drawn = wave_on(scene);
  const std::vector<Knot> before = knots(drawn);
  ASSERT_GE(before.size(), 3u);
  SurfaceHit to = drawn.paths[0].points.front();
  to.point = before[1].position + Vec3d{0.05, -0.1, 0};
  move_knot(drawn, scene, 1, to);
  for (const SurfaceHit& h : drawn.paths[0].points) {
    EXPECT_NEAR(h.point.z, 0.5, 1e-12);
    EXPECT_EQ(h.surface, 0);
  }
  EXPECT_EQ(knots(drawn)[1].position, to.point);
}

TEST(KnotEditing, BadEditsLeaveTheStrokeAsItWas) {
  Scene scene;
  scene.add_mesh(std::make_shared<TriangleMesh>(testing::uv_sphere(48, 96)));
  DrawingPlane plane;
  plane.point = {0, 0, 2};
  scene.add_plane(plane);
  DrawnStroke drawn = wave_on(scene);
  const DrawnStroke before = drawn;
  const std::size_t n = knots(drawn).size();
  SurfaceHit to = drawn.paths[0].points.front();
  try {
    move_knot(drawn, scene, n, to);
    ADD_FAILURE() << "moved a knot that does not exist";
  } catch (const EditError& e) {
    EXPECT_NE(std::string(e.what()).find("knots (0 to"), std::string::npos) << e.what();
  }
  to.surface = 1;  // the plane
  EXPECT_THROW(move_knot(drawn, scene, 0, to), EditError);
  EXPECT_EQ(drawn.curve, before.curve);
  EXPECT_EQ(drawn.paths, before.paths);
  EXPECT_FALSE(drawn.edited);
}

}  // namespace
}  // namespace sketch
