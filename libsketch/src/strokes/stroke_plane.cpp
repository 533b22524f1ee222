// SPDX-License-Identifier: BSD-3-Clause
#include "sketch/strokes/stroke_plane.h"

#include <vector>

namespace sketch {

DrawingPlane fit_plane_to_stroke(const ProjectedStroke& stroke) {
  std::vector<Vec3d> points;
  points.reserve(stroke.points.size());
  for (const auto& hit : stroke.points)
    if (hit) points.push_back(hit->point);
  return fit_plane(points);
}

}  // namespace sketch
