// SPDX-License-Identifier: BSD-3-Clause
// The active-plane rule: which surfaces a stroke may land on (on_active_plane), and the strokes
// it gives when projected onto a scene with several planes.
#include <gtest/gtest.h>

#include "sketch/strokes/active_plane.h"
#include "sketch/strokes/projection.h"
#include "strokes_test_support.h"

namespace sketch {
namespace {

using testing::grid_mesh;
using testing::looking_down;

DrawingPlane horizontal(double z) {
  DrawingPlane p;
  p.point = {0, 0, z};
  p.normal = {0, 0, 1};
  return p;
}

/// Surfaces: 0 a plane at z = 0.5, 1 a mesh (a 2 x 2 square at z = 0, lifted by `mesh_z`),
/// 2 a plane at z = -1, 3 a mesh (far off to the side).
Scene mixed_scene(double mesh_z = 0) {
  Scene scene;
  scene.add_plane(horizontal(0.5));
  scene.add_mesh(grid_mesh(4, 1), AffineTransform::translation({0, 0, mesh_z}));
  scene.add_plane(horizontal(-1));
  scene.add_mesh(grid_mesh(4, 1), AffineTransform::translation({50, 0, 0}));
  return scene;
}

TEST(ActivePlane, PlaneSurfaceCountsPlanesOnly) {
  const Scene scene = mixed_scene();
  EXPECT_EQ(plane_surface(scene, 0), 0);
  EXPECT_EQ(plane_surface(scene, 1), 2);
  EXPECT_EQ(plane_surface(scene, 2), std::nullopt);
  EXPECT_EQ(plane_surface(scene, -1), std::nullopt);
  EXPECT_EQ(plane_surface(Scene{}, 0), std::nullopt);
}

TEST(ActivePlane, PlanePlacementsGetEveryMeshAndTheActivePlane) {
  const Scene scene = mixed_scene();
  for (const Placement placement : {Placement::plane, Placement::meshes_then_plane}) {
    StrokeSettings s;
    s.placement = placement;
    s.surfaces = {0};  // replaced
    EXPECT_EQ(on_active_plane(s, scene, 1).surfaces, (std::vector<int>{1, 3, 2}));
    EXPECT_EQ(on_active_plane(s, scene, 0).surfaces, (std::vector<int>{1, 3, 0}));
    // No such plane: the settings as they are.
    EXPECT_EQ(on_active_plane(s, scene, 2), s);
    EXPECT_EQ(on_active_plane(s, scene, -1), s);
    // Everything else is kept.
    StrokeSettings expected = s;
    expected.surfaces = {1, 3, 2};
    EXPECT_EQ(on_active_plane(s, scene, 1), expected);
  }
}

TEST(ActivePlane, OtherPlacementsAreNotAboutPlanes) {
  const Scene scene = mixed_scene();
  for (const Placement placement : {Placement::meshes, Placement::first_hit_depth}) {
    StrokeSettings s;
    s.placement = placement;
    EXPECT_EQ(on_active_plane(s, scene, 1), s);
    s.surfaces = {2, 3};
    EXPECT_EQ(on_active_plane(s, scene, 0), s);
  }
}

/// Samples across the middle of the view, left to right.
std::vector<PenSample> across(const Camera& c, int n) {
  std::vector<PenSample> samples;
  for (int i = 0; i < n; ++i) {
    PenSample p;
    p.x = c.viewport_width * (0.05 + 0.9 * i / (n - 1));
    p.y = c.viewport_height * 0.5;
    samples.push_back(p);
  }
  return samples;
}

ProjectedStroke project(const Scene& scene, Placement placement, int active_plane) {
  Stroke stroke;
  stroke.camera = looking_down(5);
  stroke.samples = across(stroke.camera, 41);
  stroke.settings.placement = placement;
  stroke.settings = on_active_plane(stroke.settings, scene, active_plane);
  return project_stroke(scene, stroke);
}

TEST(ActivePlane, PlaneDrawsOnTheActivePlaneEvenBehindAnother) {
  const Scene scene = mixed_scene();
  for (const int active : {0, 1}) {
    const ProjectedStroke p = project(scene, Placement::plane, active);
    ASSERT_EQ(p.hit_count(), p.points.size()) << active;
    for (const auto& hit : p.points) {
      EXPECT_EQ(hit->surface, *plane_surface(scene, active));
      EXPECT_DOUBLE_EQ(hit->point.z, active == 0 ? 0.5 : -1.0);
    }
  }
}

TEST(ActivePlane, MeshesThenPlaneFallsBackOnTheActivePlaneOnly) {
  // The mesh lies between the two planes; the view is wider than the mesh.
  const Scene scene = mixed_scene();
  const ProjectedStroke p = project(scene, Placement::meshes_then_plane, 1);
  ASSERT_EQ(p.hit_count(), p.points.size());
  int on_mesh = 0, on_plane = 0;
  for (const auto& hit : p.points) {
    // Off the mesh the stroke goes to plane 1 (z = -1), never to plane 0 in front of it.
    EXPECT_TRUE(hit->surface == 1 || hit->surface == 2) << hit->surface;
    on_mesh += hit->surface == 1;
    on_plane += hit->surface == 2;
  }
  EXPECT_GT(on_mesh, 5);
  EXPECT_GT(on_plane, 5);
}

}  // namespace
}  // namespace sketch
