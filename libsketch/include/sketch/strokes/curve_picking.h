// SPDX-License-Identifier: BSD-3-Clause
// Picking a stroke with the pointer: which stroke's curve passes under a display point.
#pragma once

#include <cstddef>
#include <optional>
#include <span>

#include "sketch/camera/camera.h"
#include "sketch/strokes/drawn_stroke.h"

namespace sketch {

/// The stroke whose curve, as `view` shows it, passes nearest display point (x, y), if that is
/// less than `radius_px` display pixels away; nullopt otherwise. For the Select and Erase tools.
/// Each piece of a curve is its polyline at 4 steps per segment, in display coordinates; pieces
/// are not joined across their gaps, and a segment with an end behind the eye is ignored. The
/// distance is to the curve's centre line: the stroke's width does not widen it. Of strokes
/// equally near, the first (the lowest index) is picked.
std::optional<std::size_t> stroke_under_pointer(std::span<const DrawnStroke> strokes,
                                                const Camera& view, double x, double y,
                                                double radius_px);

}  // namespace sketch
