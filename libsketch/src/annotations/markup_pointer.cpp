// SPDX-License-Identifier: BSD-3-Clause
#include "sketch/annotations/markup_pointer.h"

#include <cmath>
#include <limits>

#include "sketch/strokes/projection.h"

namespace sketch {

std::optional<SurfaceHit> place_point(const Scene& scene, const Camera& view, double x, double y,
                                      const StrokeSettings& settings) {
  StrokeProjector projector(scene, view, settings);
  PenSample s;
  s.x = x;
  s.y = y;
  s.pressure = 1.0;
  projector.add(s);
  const std::optional<SurfaceHit>& hit = projector.result().points.front();
  if (!hit || hit->surface == kViewPlane) return std::nullopt;
  return hit;
}

std::optional<MarkupPoint> point_under_pointer(std::span<const Markup> markups, const Camera& view,
                                               double x, double y, double radius_px,
                                               const std::function<bool(const Markup&)>& pickable) {
  std::optional<MarkupPoint> best;
  double best_distance = radius_px, best_depth = std::numeric_limits<double>::infinity();
  for (std::size_t m = 0; m < markups.size(); ++m) {
    if (pickable && !pickable(markups[m])) continue;
    const auto& points = markups[m].points;
    for (std::size_t p = 0; p < points.size(); ++p) {
      if (!points[p].position) continue;
      const Vec3d d = view.to_display(points[p].position->point);
      if (!(d.z > 0)) continue;  // behind the eye
      const double distance = std::hypot(d.x - x, d.y - y);
      if (distance < best_distance || (distance == best_distance && best && d.z < best_depth)) {
        best_distance = distance;
        best_depth = d.z;
        best = MarkupPoint{m, p};
      }
    }
  }
  return best;
}

std::optional<SurfaceHit> slide_point(const Scene& scene, const Camera& view, double x, double y,
                                      int surface) {
  if (surface < 0) return std::nullopt;
  SurfaceFilter only;
  only.only = {surface};
  return scene.intersect(view.ray(x, y), only);
}

}  // namespace sketch
