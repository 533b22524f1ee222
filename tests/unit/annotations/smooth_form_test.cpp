// SPDX-License-Identifier: BSD-3-Clause
// The smooth form of a curve without samples: Bézier segments within their tolerance of every
// point of the bound path, ends kept, corners kept, closed paths closed.
#include "sketch/annotations/smooth_form.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace sketch {
namespace {

SurfacePath path_through(const std::vector<Vec3d>& points, bool closed = false) {
  SurfacePath p;
  for (const Vec3d& x : points) {
    SurfaceHit h;
    h.surface = 0;
    h.triangle = 0;
    h.point = x;
    p.points.push_back(h);
  }
  p.closed = closed;
  return p;
}

/// Distance from x to the curve, sampled finely enough that the sampling error is far below the
/// tolerances tested here.
double distance_to(const Curve3D& curve, const Vec3d& x) {
  double best = INFINITY;
  for (const FittedSegment& s : curve.segments)
    for (int k = 0; k <= 4000; ++k)
      best = std::min(best, length(s.curve.at(k / 4000.0) - x));
  return best;
}

/// A geodesic-like polyline: a helix on a cylinder of radius 1, many short straight pieces,
/// with a point repeated where a path crosses a mesh vertex.
std::vector<Vec3d> helix(int n) {
  std::vector<Vec3d> points;
  for (int i = 0; i <= n; ++i) {
    const double a = 3.0 * std::numbers::pi * i / n;
    points.push_back({std::cos(a), std::sin(a), 0.2 * a});
    if (i == n / 3) points.push_back(points.back());
  }
  return points;
}

TEST(SmoothForm, EveryPathPointIsWithinTheToleranceOfTheCurve) {
  const SurfacePath path = path_through(helix(300));
  const Curve3D curve = smooth_form(path);
  ASSERT_FALSE(curve.segments.empty());
  ASSERT_EQ(curve.piece_segments, std::vector<std::size_t>{curve.segments.size()});
  EXPECT_NEAR(curve.tolerance, kSmoothFormTolerance * path.length(), 1e-15);
  double worst = 0;
  for (const SurfaceHit& h : path.points)
    worst = std::max(worst, distance_to(curve, h.point));
  EXPECT_LE(worst, curve.tolerance * 1.0001);
  EXPECT_EQ(curve.segments.front().curve.p[0], path.points.front().point);
  EXPECT_EQ(curve.segments.back().curve.p[3], path.points.back().point);
  // Far fewer segments than path pieces: it is a smooth form, not the polyline again.
  EXPECT_LT(curve.segments.size(), 40u);
  EXPECT_NEAR(curve.length(), path.length(), 2 * curve.tolerance);
  EXPECT_EQ(smooth_form(path), curve);  // bit for bit
}

TEST(SmoothForm, KeepsACornerSharp) {
  // An L: the segments meet at the corner and the tangents on either side stay apart.
  std::vector<Vec3d> points;
  for (int i = 0; i <= 20; ++i)
    points.push_back({i / 20.0, 0, 0});
  for (int i = 1; i <= 20; ++i)
    points.push_back({1, i / 20.0, 0});
  const Curve3D curve = smooth_form(path_through(points));
  std::size_t at_corner = curve.segments.size();
  for (std::size_t i = 0; i + 1 < curve.segments.size(); ++i)
    if (length(curve.segments[i].curve.p[3] - Vec3d{1, 0, 0}) < 1e-12) at_corner = i;
  ASSERT_LT(at_corner, curve.segments.size());
  const auto& in = curve.segments[at_corner].curve.p;
  const auto& out = curve.segments[at_corner + 1].curve.p;
  EXPECT_GT(normalize(in[3] - in[2]).x, 0.999);    // arrives along x
  EXPECT_GT(normalize(out[1] - out[0]).y, 0.999);  // leaves along y
  for (const Vec3d& x : points)
    EXPECT_LE(distance_to(curve, x), curve.tolerance * 1.0001);
}

TEST(SmoothForm, AClosedPathEndsWhereItBegins) {
  std::vector<Vec3d> ring;
  for (int i = 0; i < 64; ++i) {
    const double a = 2 * std::numbers::pi * i / 64;
    ring.push_back({std::cos(a), std::sin(a), 0});
  }
  const SurfacePath path = path_through(ring, true);
  const Curve3D curve = smooth_form(path);
  ASSERT_FALSE(curve.segments.empty());
  EXPECT_EQ(curve.segments.back().curve.p[3], ring.front());
  // The closing piece is part of it: the point halfway along the join is on the curve too.
  EXPECT_LE(distance_to(curve, 0.5 * (ring.back() + ring.front())), curve.tolerance * 1.0001);
  EXPECT_NEAR(curve.length(), path.length(), 2 * curve.tolerance);
}

TEST(SmoothForm, APathOfOnePointHasNone) {
  EXPECT_TRUE(smooth_form(path_through({})).segments.empty());
  EXPECT_TRUE(smooth_form(path_through({{1, 2, 3}, {1, 2, 3}})).segments.empty());
  const Curve3D two = smooth_form(path_through({{0, 0, 0}, {0, 0, 2}}));
  ASSERT_EQ(two.segments.size(), 1u);
  EXPECT_NEAR(two.length(), 2, 1e-12);
}

}  // namespace
}  // namespace sketch
