// SPDX-License-Identifier: BSD-3-Clause
#include "sketch/strokes/curve.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "sketch/strokes/resample.h"
#include "sketch/strokes/smoothing.h"

namespace sketch {

double Curve3D::length() const {
  double total = 0;
  for (const FittedSegment& s : segments)
    total += s.curve.length();
  return total;
}

double stroke_pixel_size(const ProjectedStroke& projected, const Camera& camera) {
  const Vec3d w = camera.frame().w;
  std::vector<double> depths;
  depths.reserve(projected.points.size());
  for (const auto& p : projected.points)
    if (p) depths.push_back(dot(p->point - camera.position, w));
  if (depths.empty()) return 1.0;
  const auto mid = depths.begin() + static_cast<std::ptrdiff_t>(depths.size() / 2);
  std::nth_element(depths.begin(), mid, depths.end());
  const double size = camera.pixel_footprint(std::max(*mid, 0.0));
  return size > 0 && std::isfinite(size) ? size : 1.0;
}

std::vector<FittedSegment> fit_piece(const std::vector<PolylinePoint>& raw, const PieceFit& fit) {
  std::vector<PolylinePoint> points = resample_by_arc_length(raw, fit.spacing);
  FitOptions options;
  options.tolerance = fit.tolerance;
  options.corners = find_corners(points, fit.corner_angle_deg);
  points = smooth_polyline(std::move(points), fit.smoothing_passes, options.corners);
  return fit_cubic_beziers(points, options);
}

Curve3D fit_stroke(const Stroke& stroke, const ProjectedStroke& projected) {
  const StrokeSettings& s = stroke.settings;
  Curve3D curve;
  curve.pixel = stroke_pixel_size(projected, stroke.camera);
  curve.tolerance = std::max(s.tolerance_px, 1e-6) * curve.pixel;
  curve.spacing = std::max(s.spacing_px, 1e-3) * curve.pixel;
  const PieceFit fit{curve.spacing, curve.tolerance, s.corner_angle_deg, s.smoothing_passes};
  for (const StrokePiece& piece : projected.pieces) {
    std::vector<PolylinePoint> raw;
    raw.reserve(piece.size());
    for (std::size_t i = piece.first; i <= piece.last && i < projected.points.size(); ++i) {
      if (!projected.points[i]) continue;
      const double pressure = i < stroke.samples.size() ? stroke.samples[i].pressure : 1.0;
      raw.push_back({projected.points[i]->point, pressure});
    }
    const std::vector<FittedSegment> fitted = fit_piece(raw, fit);
    if (fitted.empty()) continue;
    curve.segments.insert(curve.segments.end(), fitted.begin(), fitted.end());
    curve.piece_segments.push_back(fitted.size());
  }
  return curve;
}

std::vector<std::vector<CurvePoint>> evaluate_curve_geometry(const Curve3D& curve, double width,
                                                             int per_segment) {
  per_segment = std::max(per_segment, 1);
  std::vector<std::vector<CurvePoint>> pieces;
  std::size_t next = 0;
  for (std::size_t k = 0; k < curve.piece_segments.size(); ++k) {
    const std::size_t count = curve.piece_segments[k];
    std::vector<CurvePoint> out;
    double arc = 0;
    Vec3d previous;
    for (std::size_t j = 0; j < count && next + j < curve.segments.size(); ++j) {
      const FittedSegment& seg = curve.segments[next + j];
      for (int i = (j == 0 ? 0 : 1); i <= per_segment; ++i) {
        const double t = static_cast<double>(i) / per_segment;
        CurvePoint p;
        p.position = seg.curve.at(t);
        p.pressure = bezier_value(seg.pressure, t);
        p.width = width * p.pressure;
        if (!out.empty()) arc += length(p.position - previous);
        p.arc_length = arc;
        previous = p.position;
        out.push_back(p);
      }
    }
    next += count;
    pieces.push_back(std::move(out));
  }
  return pieces;
}

namespace {

/// Sets each point's surface and triangle to those of the nearest placed sample of its piece.
void attach_to_samples(std::vector<std::vector<CurvePoint>>& pieces,
                       const ProjectedStroke& projected) {
  for (std::size_t k = 0; k < pieces.size() && k < projected.pieces.size(); ++k) {
    const StrokePiece& piece = projected.pieces[k];
    for (CurvePoint& p : pieces[k]) {
      double best = std::numeric_limits<double>::infinity();
      for (std::size_t i = piece.first; i <= piece.last && i < projected.points.size(); ++i) {
        const auto& h = projected.points[i];
        if (!h) continue;
        const Vec3d d = h->point - p.position;
        if (dot(d, d) < best) {
          best = dot(d, d);
          p.surface = h->surface;
          p.triangle = h->triangle;
        }
      }
    }
  }
}

}  // namespace

std::vector<std::vector<CurvePoint>> evaluate_curve(const Curve3D& curve,
                                                    const ProjectedStroke& projected, double width,
                                                    int per_segment) {
  auto pieces = evaluate_curve_geometry(curve, width, per_segment);
  attach_to_samples(pieces, projected);
  return pieces;
}

}  // namespace sketch
