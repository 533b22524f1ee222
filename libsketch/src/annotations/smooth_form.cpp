// SPDX-License-Identifier: BSD-3-Clause
#include "sketch/annotations/smooth_form.h"

#include <algorithm>

#include "sketch/strokes/curve_fitting.h"
#include "sketch/strokes/smoothing.h"

namespace sketch {

namespace {

constexpr double kCornerAngleDeg = 60;

}  // namespace

Curve3D smooth_form(const SurfacePath& path) {
  std::vector<PolylinePoint> points;
  points.reserve(path.points.size() + 1);
  for (const SurfaceHit& h : path.points)
    if (points.empty() || h.point != points.back().position) points.push_back({h.point, 1});
  if (path.closed && points.size() > 1 && points.front().position != points.back().position)
    points.push_back(points.front());
  Curve3D curve;
  if (points.size() < 2) return curve;
  curve.tolerance = std::max(kSmoothFormTolerance * polyline_length(points), 1e-12);
  FitOptions options;
  options.tolerance = curve.tolerance;
  options.corners = find_corners(points, kCornerAngleDeg, 1);
  curve.segments = fit_cubic_beziers(points, options);
  if (!curve.segments.empty()) curve.piece_segments.push_back(curve.segments.size());
  return curve;
}

}  // namespace sketch
