// SPDX-License-Identifier: BSD-3-Clause
// The smooth form of a curve without pen samples: cubic Bézier segments fitted to its bound
// surface polyline, for programs that want a curve rather than a polyline. The polyline stays
// the truth; the Bézier is made from it again whenever it is needed, so it never goes stale.
#pragma once

#include "sketch/annotations/surface_path.h"
#include "sketch/strokes/curve.h"

namespace sketch {

/// Fraction of a path's length that its smooth form may stray from the path's points.
inline constexpr double kSmoothFormTolerance = 1e-3;

/// One piece of cubic Bézier segments through the path's points (the first point again at the
/// end of a closed path): every point of the path within `tolerance` of the curve, where
/// `tolerance` (recorded in the result) is kSmoothFormTolerance times the path's length.
/// Segments meet with a continuous tangent except where the path turns by more than 60 degrees
/// (such a corner is kept). Points repeated in a row count once. Pressure is 1 throughout;
/// `spacing` and `pixel` are 0 (nothing was resampled). A path of fewer than two distinct
/// points has no smooth form (no segments). Deterministic, bit for bit.
Curve3D smooth_form(const SurfacePath& path);

}  // namespace sketch
