// SPDX-License-Identifier: BSD-3-Clause
// Smoothing a polyline while keeping its ends (and any pinned points) where they are.
#pragma once

#include <cstddef>
#include <vector>

#include "sketch/strokes/resample.h"

namespace sketch {

/// `passes` rounds of Laplacian smoothing, p_i <- (p_{i-1} + 2 p_i + p_{i+1}) / 4 (pressure too).
/// The first and last points, and every index in `pinned` (corners), never move.
std::vector<PolylinePoint> smooth_polyline(std::vector<PolylinePoint> points, int passes,
                                           const std::vector<std::size_t>& pinned = {});

/// Indices (never the ends) where the polyline turns by more than `angle_deg` degrees,
/// measured over `reach` points on either side; only the sharpest point of a turn is reported.
std::vector<std::size_t> find_corners(const std::vector<PolylinePoint>& points, double angle_deg,
                                      std::size_t reach = 2);

}  // namespace sketch
