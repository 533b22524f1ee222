// SPDX-License-Identifier: BSD-3-Clause
#include <gtest/gtest.h>

#include <cmath>

#include "sketch/strokes/projection.h"
#include "strokes_test_support.h"

namespace sketch {
namespace {

using testing::contract_ray;
using testing::grid_mesh;
using testing::looking_down;
using testing::sphere_mesh;
using testing::wavy_samples;

Stroke make_stroke(const Camera& c, std::vector<PenSample> samples, Placement placement,
                   OnMiss on_miss = OnMiss::split) {
  Stroke s;
  s.camera = c;
  s.samples = std::move(samples);
  s.settings.placement = placement;
  s.settings.on_miss = on_miss;
  return s;
}

TEST(Projection, MatchesIndependentRaysOntoAPlaneAndATiltedMesh) {
  for (bool parallel : {false, true}) {
    Camera c = looking_down(6, 35);
    c.position = {1, -2, 6};
    c.view_up = {0.2, 1, 0};
    c.parallel_projection = parallel;
    c.parallel_scale = 2.5;
    Scene scene;
    // The grid tilted 25 degrees about x and lifted: world plane through (0,0,0.5).
    const AffineTransform t =
        AffineTransform::translation({0, 0, 0.5}) * AffineTransform::rotation({1, 0, 0}, 25);
    scene.add_mesh(grid_mesh(16, 10), t);
    const Vec3d n = normalize(t.apply_normal({0, 0, 1}));
    const Vec3d p0{0, 0, 0.5};
    const Stroke stroke = make_stroke(c, wavy_samples(c, 300, 60), Placement::meshes);
    const ProjectedStroke projected = project_stroke(scene, stroke);
    ASSERT_EQ(projected.points.size(), 300u);
    ASSERT_EQ(projected.pieces.size(), 1u) << "parallel " << parallel;
    for (std::size_t i = 0; i < stroke.samples.size(); ++i) {
      Vec3d o, d;
      contract_ray(c, stroke.samples[i].x, stroke.samples[i].y, o, d);
      const double tt = dot(n, p0 - o) / dot(n, d);
      const Vec3d expected = o + d * tt;
      ASSERT_TRUE(projected.points[i]) << i;
      EXPECT_NEAR(length(projected.points[i]->point - expected), 0, 1e-5 * (1 + tt)) << i;
      EXPECT_EQ(projected.points[i]->surface, 0);
      EXPECT_NEAR(std::abs(dot(projected.points[i]->normal, n)), 1, 1e-9);
      EXPECT_LT(dot(projected.points[i]->normal, d), 0);
    }
  }
}

TEST(Projection, SplitsAtMissesOrCarriesOnAViewPlane) {
  const Camera c = looking_down(5);
  Scene scene;
  scene.add_mesh(grid_mesh(4, 0.6f));  // covers the middle of the view only
  std::vector<PenSample> samples;
  for (int i = 0; i <= 100; ++i)  // across the whole width, at the centre height
    samples.push_back({4.0 * i, 150, 1, 0, 0, 0.01 * i});
  auto split = project_stroke(scene, make_stroke(c, samples, Placement::meshes));
  ASSERT_EQ(split.pieces.size(), 1u);
  EXPECT_GT(split.pieces[0].first, 0u);
  EXPECT_LT(split.pieces[0].last, 100u);
  EXPECT_FALSE(split.points[0]);
  EXPECT_FALSE(split.points[100]);

  // A gap in the middle: two pieces by default, one carried piece with on_miss = plane.
  Scene gap;
  gap.add_mesh(grid_mesh(2, 0.3f), AffineTransform::translation({-0.6, 0, 0}));
  gap.add_mesh(grid_mesh(2, 0.3f), AffineTransform::translation({0.6, 0, 0}));
  std::vector<PenSample> across;
  for (int i = 0; i <= 100; ++i) {
    // From world x = -0.8 to 0.8 on z = 0: display x from the contract's inverse.
    const Vec3d d = c.to_display({-0.8 + 1.6 * i / 100.0, 0, 0});
    across.push_back({d.x, d.y, 1, 0, 0, 0.01 * i});
  }
  auto two = project_stroke(gap, make_stroke(c, across, Placement::meshes));
  ASSERT_EQ(two.pieces.size(), 2u);
  EXPECT_EQ(two.points[two.pieces[0].first]->surface, 0);
  EXPECT_EQ(two.points[two.pieces[1].first]->surface, 1);
  auto carried = project_stroke(gap, make_stroke(c, across, Placement::meshes, OnMiss::plane));
  ASSERT_EQ(carried.pieces.size(), 1u);
  int view_plane_points = 0;
  for (std::size_t i = carried.pieces[0].first; i <= carried.pieces[0].last; ++i) {
    ASSERT_TRUE(carried.points[i]);
    if (carried.points[i]->surface == kViewPlane) {
      ++view_plane_points;
      EXPECT_NEAR(carried.points[i]->point.z, 0, 1e-9);  // at the last hit's depth
      EXPECT_EQ(carried.points[i]->triangle, -1);
    }
  }
  EXPECT_GT(view_plane_points, 10);
}

TEST(Projection, DepthJumpAtASilhouetteSplits) {
  const Camera c = looking_down(5);
  Scene scene;
  scene.add_mesh(grid_mesh(4, 0.5f), AffineTransform::translation({0, 0, 0.5}));
  DrawingPlane floor;
  floor.point = {0, 0, -2};
  scene.add_plane(floor);
  std::vector<PenSample> samples;
  for (int i = 0; i <= 200; ++i)
    samples.push_back({200 + 0.5 * i, 150, 1, 0, 0, 0.01 * i});  // from the centre outwards
  auto p = project_stroke(scene, make_stroke(c, samples, Placement::meshes_then_plane));
  ASSERT_EQ(p.pieces.size(), 2u);
  EXPECT_EQ(p.points[p.pieces[0].last]->surface, 0);
  EXPECT_EQ(p.points[p.pieces[1].first]->surface, 1);
  EXPECT_EQ(p.pieces[0].last + 1, p.pieces[1].first);
  // Onto the plane only: one piece, all on the floor.
  auto flat = project_stroke(scene, make_stroke(c, samples, Placement::plane));
  ASSERT_EQ(flat.pieces.size(), 1u);
  EXPECT_EQ(flat.hit_count(), samples.size());
  for (auto& h : flat.points)
    EXPECT_NEAR(h->point.z, -2, 1e-9);
}

TEST(Projection, FirstHitDepthPlacesEverySampleOnOneViewPlane) {
  const Camera c = looking_down(5);
  Scene scene;
  scene.add_mesh(grid_mesh(2, 0.5f), AffineTransform::translation({0.3, 0, 0.7}));
  std::vector<PenSample> samples;
  for (int i = 0; i <= 100; ++i)
    samples.push_back({100 + 2.0 * i, 150, 1, 0, 0, 0.01 * i});
  StrokeProjector projector(scene, c, make_stroke(c, {}, Placement::first_hit_depth).settings);
  std::size_t reset_at = 1000;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const std::size_t changed = projector.add(samples[i]);
    if (changed != i) reset_at = i;
    EXPECT_TRUE(changed == i || changed == 0);
  }
  EXPECT_LT(reset_at, samples.size());
  EXPECT_GT(reset_at, 0u);  // the first samples miss the mesh, then are placed
  const ProjectedStroke& p = projector.result();
  ASSERT_EQ(p.pieces.size(), 1u);
  EXPECT_EQ(p.hit_count(), samples.size());
  for (auto& h : p.points) {
    EXPECT_NEAR(h->point.z, 0.7, 1e-9);
    EXPECT_EQ(h->surface, kViewPlane);
  }
  // Incremental and all-at-once agree.
  auto all = project_stroke(scene, make_stroke(c, samples, Placement::first_hit_depth));
  ASSERT_EQ(all.points.size(), p.points.size());
  for (std::size_t i = 0; i < all.points.size(); ++i)
    EXPECT_EQ(all.points[i]->point, p.points[i]->point);
}

TEST(Projection, DrawOnlyOnChosenSurfaces) {
  const Camera c = looking_down(5);
  Scene scene;
  scene.add_mesh(grid_mesh(2, 2), AffineTransform::translation({0, 0, 0.5}));
  scene.add_mesh(grid_mesh(2, 2));
  Stroke s = make_stroke(c, wavy_samples(c, 50, 10), Placement::meshes);
  s.settings.surfaces = {1};
  auto p = project_stroke(scene, s);
  ASSERT_EQ(p.hit_count(), 50u);
  for (auto& h : p.points)
    EXPECT_EQ(h->surface, 1);
}

TEST(Projection, DisplayOffsetIsAFractionOfAPixelAlongTheNormal) {
  const Camera c = looking_down(5);
  Scene scene;
  scene.add_mesh(grid_mesh(2, 2));
  auto h = scene.intersect(c.ray(200, 150));
  ASSERT_TRUE(h);
  StrokeSettings s;
  const Vec3d shown = display_point(*h, c, s);
  EXPECT_NEAR(shown.z, s.display_offset_px * c.pixel_footprint(5), 1e-9);
  EXPECT_GT(shown.z, 0);
}

TEST(Projection, AllAtOnceEqualsSampleBySampleForEveryPlacement) {
  // Two meshes that overlap in view (one moved, one in front of the other at places), a plane
  // behind them, and a stroke that runs over both, off them and back: the packets of
  // add_all must give every sample exactly the point add() gives it, and the same pieces.
  Camera c = looking_down(6, 40);
  c.position = {0.4, -1.5, 6};
  c.view_up = {0.1, 1, 0};
  Scene scene;
  scene.add_mesh(sphere_mesh(24, 48, 1.2f), AffineTransform::translation({0.8, 0.2, 0.3}));
  scene.add_mesh(grid_mesh(20, 1.5f), AffineTransform::translation({-0.5, 0, 1}) *
                                          AffineTransform::rotation({0, 1, 0}, 30));
  DrawingPlane floor;
  floor.point = {0, 0, -3};
  scene.add_plane(floor);
  std::vector<PenSample> samples = wavy_samples(c, 400, 120);
  for (int i = 0; i < 200; ++i)  // off the meshes to the right and back
    samples.push_back({300 + 2.0 * i - (i > 100 ? 4.0 * (i - 100) : 0), 160, 1, 0, 0, 0.01 * i});
  for (const Placement placement : {Placement::meshes, Placement::plane,
                                    Placement::meshes_then_plane, Placement::first_hit_depth}) {
    for (const OnMiss on_miss : {OnMiss::split, OnMiss::plane}) {
      const Stroke stroke = make_stroke(c, samples, placement, on_miss);
      StrokeProjector one(scene, c, stroke.settings);
      for (const PenSample& sample : samples)
        one.add(sample);
      const ProjectedStroke a = one.take();
      const ProjectedStroke b = project_stroke(scene, stroke);
      ASSERT_EQ(a.points.size(), b.points.size());
      EXPECT_EQ(a.pieces, b.pieces) << static_cast<int>(placement);
      EXPECT_GT(a.hit_count(), 100u);
      for (std::size_t i = 0; i < a.points.size(); ++i) {
        ASSERT_EQ(a.points[i].has_value(), b.points[i].has_value()) << i;
        if (!a.points[i]) continue;
        EXPECT_EQ(a.points[i]->point, b.points[i]->point) << i;
        EXPECT_EQ(a.points[i]->surface, b.points[i]->surface) << i;
        EXPECT_EQ(a.points[i]->triangle, b.points[i]->triangle) << i;
        EXPECT_EQ(a.points[i]->t, b.points[i]->t) << i;
      }
    }
  }
}

}  // namespace
}  // namespace sketch
