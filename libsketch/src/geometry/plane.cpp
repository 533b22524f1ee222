// SPDX-License-Identifier: BSD-3-Clause
#include "sketch/geometry/plane.h"

#include <cmath>

namespace sketch {

void DrawingPlane::axes(Vec3d& u, Vec3d& v) const {
  const Vec3d n = normalize(normal);
  Vec3d a = u_axis - n * dot(u_axis, n);
  if (length(a) < 1e-12) {
    // u_axis is along the normal: take any perpendicular axis.
    a = std::abs(n.x) < 0.9 ? cross(n, Vec3d{1, 0, 0}) : cross(n, Vec3d{0, 1, 0});
  }
  u = normalize(a);
  v = cross(n, u);
}

std::optional<double> intersect_plane(const RayD& ray, const DrawingPlane& plane) {
  const double denom = dot(plane.normal, ray.direction);
  if (denom == 0 || !std::isfinite(denom)) return std::nullopt;
  const double t = dot(plane.normal, plane.point - ray.origin) / denom;
  if (!(t > 0) || !std::isfinite(t)) return std::nullopt;
  if (plane.bounded()) {
    Vec3d u, v;
    plane.axes(u, v);
    const Vec3d local = ray.at(t) - plane.point;
    if (std::abs(dot(local, u)) > plane.half_width || std::abs(dot(local, v)) > plane.half_height)
      return std::nullopt;
  }
  return t;
}

}  // namespace sketch
