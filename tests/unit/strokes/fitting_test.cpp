// SPDX-License-Identifier: BSD-3-Clause
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include "sketch/strokes/bezier.h"
#include "sketch/strokes/curve.h"
#include "sketch/strokes/curve_fitting.h"
#include "sketch/strokes/resample.h"
#include "sketch/strokes/smoothing.h"
#include "strokes_test_support.h"

namespace sketch {
namespace {

using testing::distance_to_curve;

std::vector<PolylinePoint> helix(int n, double noise, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> g(0, noise);
  std::vector<PolylinePoint> pts;
  for (int i = 0; i < n; ++i) {
    const double t = 4 * std::numbers::pi * i / (n - 1);
    pts.push_back(
        {{std::cos(t) + g(rng), std::sin(t) + g(rng), 0.1 * t + g(rng)}, 0.5 + 0.4 * std::sin(t)});
  }
  return pts;
}

TEST(Resample, EqualStepsKeepingTheEnds) {
  std::vector<PolylinePoint> line{{{0, 0, 0}, 0}, {{1, 0, 0}, 1}, {{1, 0, 0}, 1}, {{1, 2, 0}, 0}};
  auto r = resample_by_arc_length(line, 0.25);
  ASSERT_EQ(r.size(), 13u);
  EXPECT_EQ(r.front().position, line.front().position);
  EXPECT_EQ(r.back().position, line.back().position);
  for (std::size_t i = 1; i < r.size(); ++i)
    EXPECT_NEAR(length(r[i].position - r[i - 1].position), 0.25, 1e-12);
  EXPECT_NEAR(r[2].pressure, 0.5, 1e-12);
  EXPECT_EQ(resample_by_arc_length({{{1, 1, 1}, 1}, {{1, 1, 1}, 1}}, 0.1).size(), 1u);
  EXPECT_EQ(resample_by_arc_length({{{0, 0, 0}, 1}, {{0.01, 0, 0}, 1}}, 0.1).size(), 2u);
  EXPECT_THROW(resample_by_arc_length(line, 0), std::invalid_argument);
}

TEST(Smoothing, KeepsEndsAndCornersAndFindsCorners) {
  std::vector<PolylinePoint> vee;
  for (int i = 0; i <= 20; ++i)
    vee.push_back({{i * 0.1, std::abs(i - 10) * 0.1, 0}, 1});
  const auto corners = find_corners(vee, 60);
  ASSERT_EQ(corners, std::vector<std::size_t>{10});
  auto smooth = smooth_polyline(vee, 5, corners);
  EXPECT_EQ(smooth.front().position, vee.front().position);
  EXPECT_EQ(smooth.back().position, vee.back().position);
  EXPECT_EQ(smooth[10].position, vee[10].position);
  EXPECT_TRUE(find_corners(helix(200, 0, 1), 60).empty());
}

TEST(Bezier, LengthAndClosestPoint) {
  const CubicBezier line{{Vec3d{0, 0, 0}, Vec3d{1, 0, 0}, Vec3d{2, 0, 0}, Vec3d{3, 0, 0}}};
  EXPECT_NEAR(line.length(), 3, 1e-12);
  EXPECT_NEAR(line.closest_parameter({1.5, 1, 0}), 0.5, 1e-9);
  // A quarter circle approximation: length close to pi/2.
  const double k = 0.5522847498;
  const CubicBezier arc{{Vec3d{1, 0, 0}, Vec3d{1, k, 0}, Vec3d{k, 1, 0}, Vec3d{0, 1, 0}}};
  EXPECT_NEAR(arc.length(), std::numbers::pi / 2, 1e-3);
}

TEST(CurveFitting, EveryPointWithinTolerance) {
  for (unsigned seed = 1; seed <= 20; ++seed) {
    for (double tol : {0.05, 0.01, 0.002}) {
      const auto pts = helix(150 + 10 * seed, 0.002 * (seed % 4), seed);
      FitOptions o;
      o.tolerance = tol;
      const auto segs = fit_cubic_beziers(pts, o);
      ASSERT_FALSE(segs.empty());
      EXPECT_EQ(segs.front().curve.p[0], pts.front().position);
      EXPECT_EQ(segs.back().curve.p[3], pts.back().position);
      for (std::size_t i = 1; i < segs.size(); ++i) {
        EXPECT_EQ(segs[i].curve.p[0], segs[i - 1].curve.p[3]);
        // G1: the handles on both sides of a joint are parallel and opposite.
        const Vec3d a = normalize(segs[i - 1].curve.p[3] - segs[i - 1].curve.p[2]);
        const Vec3d b = normalize(segs[i].curve.p[1] - segs[i].curve.p[0]);
        EXPECT_NEAR(dot(a, b), 1, 1e-9);
      }
      for (const auto& p : pts)
        ASSERT_LE(distance_to_curve(segs, p.position), tol * (1 + 1e-9)) << seed << " " << tol;
      // Without noise it really compresses.
      if (seed % 4 == 0) EXPECT_LT(segs.size(), pts.size() / 5) << seed << " " << tol;
    }
  }
}

TEST(CurveFitting, CornersStaySharpAndPressureFollows) {
  std::vector<PolylinePoint> vee;
  for (int i = 0; i <= 40; ++i)
    vee.push_back({{i * 0.05, std::abs(i - 20) * 0.05, 0}, i <= 20 ? 0.2 : 0.9});
  FitOptions o;
  o.tolerance = 1e-3;
  o.corners = find_corners(vee, 60);
  const auto segs = fit_cubic_beziers(vee, o);
  ASSERT_EQ(segs.size(), 2u);
  EXPECT_EQ(segs[0].curve.p[3], vee[20].position);
  for (const auto& p : vee)
    EXPECT_LE(distance_to_curve(segs, p.position), 1e-3);
  EXPECT_NEAR(bezier_value(segs[0].pressure, 0.5), 0.2, 1e-9);
  EXPECT_NEAR(bezier_value(segs[1].pressure, 1), 0.9, 1e-12);
  EXPECT_GT(bezier_value(segs[1].pressure, 0.5), 0.5);
}

TEST(CurveFitting, DegenerateInputs) {
  FitOptions o;
  EXPECT_TRUE(fit_cubic_beziers({}, o).empty());
  const auto one = fit_cubic_beziers({{{1, 2, 3}, 0.5}}, o);
  ASSERT_EQ(one.size(), 1u);
  EXPECT_EQ(one[0].curve.p[3], (Vec3d{1, 2, 3}));
  const auto two = fit_cubic_beziers({{{0, 0, 0}, 1}, {{1, 0, 0}, 1}}, o);
  ASSERT_EQ(two.size(), 1u);
  EXPECT_NEAR(two[0].curve.length(), 1, 1e-12);
  // Repeated points and a closed loop.
  std::vector<PolylinePoint> loop;
  for (int i = 0; i <= 64; ++i) {
    const double t = 2 * std::numbers::pi * i / 64;
    loop.push_back({{std::cos(t), std::sin(t), 0}, 1});
    loop.push_back(loop.back());
  }
  o.tolerance = 1e-3;
  const auto segs = fit_cubic_beziers(loop, o);
  for (const auto& p : loop)
    EXPECT_LE(distance_to_curve(segs, p.position), 1e-3);
}

/// A 400-sample wavy stroke over a sphere of radius 2, seen from 5 above its centre.
struct StrokeOverSphere {
  Scene scene;
  Stroke stroke;
  StrokeOverSphere() {
    scene.add_mesh(testing::sphere_mesh(48, 96, 2.0f));
    stroke.camera = testing::looking_down(5);
    stroke.samples = testing::wavy_samples(stroke.camera, 400, 50);
  }
};

TEST(FitStroke, WithinToleranceOfEveryRetainedSampleAndDeterministic) {
  const StrokeOverSphere f;
  const Scene& scene = f.scene;
  const Stroke& s = f.stroke;
  const ProjectedStroke projected = project_stroke(scene, s);
  ASSERT_EQ(projected.pieces.size(), 1u);
  const Curve3D curve = fit_stroke(s, projected);
  EXPECT_NEAR(curve.tolerance, 0.5 * curve.pixel, 1e-15);
  ASSERT_EQ(curve.piece_segments.size(), 1u);
  // The retained samples, as fit_stroke forms them.
  std::vector<PolylinePoint> raw;
  for (std::size_t i = 0; i < projected.points.size(); ++i)
    raw.push_back({projected.points[i]->point, s.samples[i].pressure});
  auto pts = resample_by_arc_length(raw, curve.spacing);
  const auto corners = find_corners(pts, s.settings.corner_angle_deg);
  pts = smooth_polyline(pts, s.settings.smoothing_passes, corners);
  for (const auto& p : pts)
    ASSERT_LE(distance_to_curve(curve.segments, p.position), curve.tolerance * (1 + 1e-9));
  // The raw hits are close too: within the tolerance plus what smoothing moved.
  for (const auto& p : raw)
    EXPECT_LE(distance_to_curve(curve.segments, p.position), 3 * curve.tolerance);
  EXPECT_EQ(fit_stroke(s, projected), curve);
  // A tolerance in pixels gives the same look at every zoom: half the distance, half the
  // world tolerance.
  Stroke near = s;
  near.camera.position = {0, 0, 2.5};
  const Curve3D near_curve = fit_stroke(near, project_stroke(scene, near));
  EXPECT_LT(near_curve.tolerance, curve.tolerance * 0.5);
  EXPECT_GT(curve.length(), 0);
}

TEST(EvaluateCurve, GeometryForDrawingAndAttachmentForExports) {
  const StrokeOverSphere f;
  const Stroke& s = f.stroke;
  const ProjectedStroke projected = project_stroke(f.scene, s);
  const Curve3D curve = fit_stroke(s, projected);
  const auto full = evaluate_curve(curve, projected, 0.5, 6);
  const auto shape = evaluate_curve_geometry(curve, 0.5, 6);
  ASSERT_EQ(full.size(), shape.size());
  ASSERT_FALSE(full.empty());
  ASSERT_EQ(full.size(), projected.pieces.size());
  // How far a curve point can be from its nearest placed sample: half the largest gap between
  // neighbouring samples, plus what smoothing and the fit moved (3 tolerances, as above).
  double gap = 0;
  for (std::size_t i = 1; i < projected.points.size(); ++i)
    if (projected.points[i] && projected.points[i - 1])
      gap = std::max(gap, length(projected.points[i]->point - projected.points[i - 1]->point));
  const double reach = gap / 2 + 3 * curve.tolerance;
  const TriangleMesh& sphere = f.scene.mesh(0);
  for (std::size_t k = 0; k < full.size(); ++k) {
    ASSERT_EQ(full[k].size(), shape[k].size());
    for (std::size_t i = 0; i < full[k].size(); ++i) {
      EXPECT_EQ(full[k][i].position, shape[k][i].position);
      EXPECT_EQ(full[k][i].width, shape[k][i].width);
      EXPECT_EQ(full[k][i].arc_length, shape[k][i].arc_length);
      EXPECT_EQ(shape[k][i].surface, kViewPlane);  // not attached
      EXPECT_EQ(shape[k][i].triangle, -1);
      // Attached: on the sphere (surface 0), to the triangle of the nearest placed sample of
      // the piece, a triangle next to the point.
      const CurvePoint& p = full[k][i];
      EXPECT_EQ(p.surface, 0);
      ASSERT_GE(p.triangle, 0);
      const SurfaceHit* nearest = nullptr;
      for (std::size_t j = projected.pieces[k].first; j <= projected.pieces[k].last; ++j) {
        const auto& h = projected.points[j];
        if (h && (!nearest || length(h->point - p.position) < length(nearest->point - p.position)))
          nearest = &*h;
      }
      ASSERT_NE(nearest, nullptr);
      EXPECT_EQ(p.triangle, nearest->triangle);
      EXPECT_LE(length(nearest->point - p.position), reach);
      const auto& tri = sphere.triangles[static_cast<std::size_t>(p.triangle)];
      Vec3d centroid{0, 0, 0};
      double edge = 0;
      for (int v = 0; v < 3; ++v) {
        centroid = centroid + Vec3d(sphere.positions[tri[v]]) / 3.0;
        edge = std::max(edge, length(Vec3d(sphere.positions[tri[v]]) -
                                     Vec3d(sphere.positions[tri[(v + 1) % 3]])));
      }
      EXPECT_LE(length(centroid - p.position), reach + edge);
    }
  }
}

}  // namespace
}  // namespace sketch
