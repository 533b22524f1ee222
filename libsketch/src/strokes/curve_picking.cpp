// SPDX-License-Identifier: BSD-3-Clause
#include "sketch/strokes/curve_picking.h"

#include <algorithm>
#include <cmath>

#include "sketch/strokes/curve.h"

namespace sketch {
namespace {

/// Display distance from (x, y) to the segment a-b (display points).
double distance_to_segment(const Vec3d& a, const Vec3d& b, double x, double y) {
  const double dx = b.x - a.x, dy = b.y - a.y, len2 = dx * dx + dy * dy;
  const double u = len2 > 0 ? std::clamp(((x - a.x) * dx + (y - a.y) * dy) / len2, 0.0, 1.0) : 0;
  return std::hypot(a.x + u * dx - x, a.y + u * dy - y);
}

}  // namespace

std::optional<std::size_t> stroke_under_pointer(std::span<const DrawnStroke> strokes,
                                                const Camera& view, double x, double y,
                                                double radius_px) {
  std::optional<std::size_t> best;
  double best_distance = radius_px;
  for (std::size_t i = 0; i < strokes.size(); ++i) {
    const DrawnStroke& s = strokes[i];
    for (const auto& piece : evaluate_curve_geometry(s.curve, s.width, 4)) {
      for (std::size_t k = 0; k + 1 < piece.size(); ++k) {
        const Vec3d a = view.to_display(piece[k].position);
        const Vec3d b = view.to_display(piece[k + 1].position);
        if (a.z <= 0 || b.z <= 0) continue;  // behind the eye
        const double d = distance_to_segment(a, b, x, y);
        if (d < best_distance) {
          best_distance = d;
          best = i;
        }
      }
    }
  }
  return best;
}

}  // namespace sketch
