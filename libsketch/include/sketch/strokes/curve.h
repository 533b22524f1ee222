// SPDX-License-Identifier: BSD-3-Clause
// The 3D curve of a stroke: fitted Bézier segments with pressure, in pieces; and the pipeline
// from projected samples to it (resample, smooth, fit).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "sketch/strokes/curve_fitting.h"
#include "sketch/strokes/projection.h"
#include "sketch/strokes/stroke.h"

namespace sketch {

struct Curve3D {
  /// All segments, piece after piece.
  std::vector<FittedSegment> segments;
  /// Number of segments of each piece (a piece is a continuous curve; pieces do not join).
  std::vector<std::size_t> piece_segments;
  double tolerance = 0;  ///< world units used by the fit
  double spacing = 0;    ///< world resampling step used
  double pixel = 0;      ///< world size of one pixel at the stroke's depth

  /// Total arc length in world units.
  double length() const;
  bool operator==(const Curve3D&) const = default;
};

/// World size of one pixel at the stroke's depth: the pixel footprint of the drawing camera at
/// the median depth of the placed points (1 if nothing was placed).
double stroke_pixel_size(const ProjectedStroke& projected, const Camera& camera);

/// How one continuous piece of placed points becomes Bézier segments (world units).
struct PieceFit {
  double spacing = 0;            ///< resampling step along the arc length
  double tolerance = 0;          ///< largest distance of the fitted curve from the smoothed points
  double corner_angle_deg = 70;  ///< turns sharper than this are corners, kept sharp
  int smoothing_passes = 2;      ///< passes of smoothing, ends and corners kept
};

/// Resamples `raw` by arc length, finds its corners, smooths it and fits it with cubic Bézier
/// segments; empty when `raw` is too short to fit. Deterministic, bit for bit.
std::vector<FittedSegment> fit_piece(const std::vector<PolylinePoint>& raw, const PieceFit& fit);

/// fit_piece on each piece, with the tolerance and spacing of `stroke.settings` turned into
/// world units at the stroke's depth. Deterministic: the same input gives the same curve, bit
/// for bit.
Curve3D fit_stroke(const Stroke& stroke, const ProjectedStroke& projected);

/// One evaluated point of a curve, for exports and rendering.
struct CurvePoint {
  Vec3d position;
  double pressure = 1;
  double width = 0;            ///< stroke width (world) at full pressure times pressure
  double arc_length = 0;       ///< from the start of its piece
  int surface = kViewPlane;    ///< surface of the nearest placed sample of the piece
  std::int64_t triangle = -1;  ///< its triangle (-1 on planes and view planes)
};

/// Each piece evaluated at `per_segment` steps per segment (plus its end point): positions,
/// pressure, width and arc length; surface and triangle keep their defaults. For drawing.
std::vector<std::vector<CurvePoint>> evaluate_curve_geometry(const Curve3D& curve, double width,
                                                             int per_segment = 8);
/// evaluate_curve_geometry, with each point's surface and triangle set to those of the nearest
/// placed sample of its piece (a search over the piece's samples per point: for exports, not
/// for every frame).
std::vector<std::vector<CurvePoint>> evaluate_curve(const Curve3D& curve,
                                                    const ProjectedStroke& projected, double width,
                                                    int per_segment = 8);

}  // namespace sketch
