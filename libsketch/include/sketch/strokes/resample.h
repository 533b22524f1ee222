// SPDX-License-Identifier: BSD-3-Clause
// Resampling a 3D polyline at equal arc-length steps, carrying pen pressure along.
#pragma once

#include <vector>

#include "sketch/geometry/vec.h"

namespace sketch {

/// A point of a polyline with the pen pressure there.
struct PolylinePoint {
  Vec3d position;
  double pressure = 1;
  bool operator==(const PolylinePoint&) const = default;
};

/// Total length of the polyline.
double polyline_length(const std::vector<PolylinePoint>& points);

/// Points at equal steps of arc length (world units) no longer than `spacing`: the first and
/// last points are kept exactly, consecutive duplicates vanish, pressure is interpolated
/// linearly along each edge. A polyline shorter than `spacing` keeps its two ends; a single
/// point (or all points equal) gives one point. `spacing` must be positive.
std::vector<PolylinePoint> resample_by_arc_length(const std::vector<PolylinePoint>& points,
                                                  double spacing);

}  // namespace sketch
