// SPDX-License-Identifier: BSD-3-Clause
// The drawing plane of a stroke: the plane fitted to the points a stroke was placed at.
#pragma once

#include "sketch/geometry/plane.h"
#include "sketch/strokes/projection.h"

namespace sketch {

/// fit_plane of the stroke's placed points (the samples that missed are left out). Throws
/// std::invalid_argument as fit_plane does: fewer than 3 placed points, or all collinear.
DrawingPlane fit_plane_to_stroke(const ProjectedStroke& stroke);

}  // namespace sketch
