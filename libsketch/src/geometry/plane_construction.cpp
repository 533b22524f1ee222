// SPDX-License-Identifier: BSD-3-Clause
#include "sketch/geometry/plane_construction.h"

namespace sketch {

Vec3d new_plane_point(const WorldBounds& bounds) {
  return bounds.empty() ? Vec3d{} : bounds.center();
}

DrawingPlane default_plane(const WorldBounds& bounds) {
  DrawingPlane plane;
  plane.point = new_plane_point(bounds);
  plane.normal = {0, 0, 1};
  return plane;
}

DrawingPlane with_normal(DrawingPlane plane, const Vec3d& normal) {
  plane.normal = normal;
  return plane;
}

DrawingPlane through_point(DrawingPlane plane, const Vec3d& point) {
  plane.point = point;
  return plane;
}

DrawingPlane facing_view(const Vec3d& point, const Vec3d& view_direction) {
  DrawingPlane plane;
  plane.point = point;
  plane.normal = -normalize(view_direction);
  return plane;
}

DrawingPlane along_surface_normal(const Vec3d& point, const Vec3d& surface_normal,
                                  const Vec3d& view_direction, const Vec3d& view_right) {
  const Vec3d sn = normalize(surface_normal);
  const Vec3d view = normalize(view_direction);
  Vec3d n = view - sn * dot(view, sn);
  if (length(n) < 1e-9) n = view_right;
  DrawingPlane plane;
  plane.point = point;
  plane.normal = normalize(n);
  plane.u_axis = sn;
  return plane;
}

WorldBounds plane_handle_bounds(const DrawingPlane& plane, const WorldBounds& bounds) {
  if (!bounds.empty()) return bounds;
  WorldBounds around;
  around.grow(plane.point - Vec3d{1, 1, 1});
  around.grow(plane.point + Vec3d{1, 1, 1});
  return around;
}

}  // namespace sketch
