// SPDX-License-Identifier: BSD-3-Clause
// Fitting piecewise cubic Béziers to points by least squares (Schneider, "An Algorithm for
// Automatically Fitting Digitized Curves", Graphics Gems, 1990).
#pragma once

#include <array>
#include <vector>

#include "sketch/strokes/bezier.h"
#include "sketch/strokes/resample.h"

namespace sketch {

struct FitOptions {
  double tolerance = 1e-3;    ///< world units: every input point ends within this of the curve
  int newton_iterations = 8;  ///< reparameterisation rounds before splitting
  /// Try reparameterising when the error is within this factor of the tolerance; split
  /// straight away when it is worse.
  double reparameterize_factor = 4;
  /// Corners: the fit splits there and does not keep the tangent continuous.
  std::vector<std::size_t> corners;
};

/// A fitted segment with the pressure fitted alongside on the same parameters.
struct FittedSegment {
  CubicBezier curve;
  std::array<double, 4> pressure{1, 1, 1, 1};
  bool operator==(const FittedSegment&) const = default;
};

/// Fits consecutive segments, G1-continuous except at corners: the first segment starts at the
/// first point, the last ends at the last one. For every input point P_i the fit keeps a
/// parameter u_i on some segment with |B(u_i) - P_i| <= tolerance, so every point is within
/// the tolerance of the curve. One point gives one degenerate segment; none gives none.
std::vector<FittedSegment> fit_cubic_beziers(const std::vector<PolylinePoint>& points,
                                             const FitOptions& options);

}  // namespace sketch
