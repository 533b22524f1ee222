// SPDX-License-Identifier: BSD-3-Clause
#include "sketch/camera/camera_moves.h"

#include <cmath>
#include <numbers>

namespace sketch {

Vec3d rotate_about(const Vec3d& p, const Vec3d& centre, const Vec3d& axis, double degrees) {
  // Rodrigues' rotation of p - centre about the unit axis k.
  const Vec3d k = normalize(axis);
  const double a = degrees * std::numbers::pi / 180.0;
  const double c = std::cos(a), s = std::sin(a);
  const Vec3d d = p - centre;
  return centre + d * c + cross(k, d) * s + k * (dot(k, d) * (1 - c));
}

Camera orbit(Camera camera, double dx, double dy) {
  const Vec3d& f = camera.focal_point;
  // Azimuth: about the view up through the focal point.
  camera.position = rotate_about(camera.position, f, camera.view_up, -dx * kOrbitDegreesPerPixel);
  // Elevation: about the camera's left, the view up turning with the eye.
  const Vec3d left = -camera.frame().u;
  const double elevation = -dy * kOrbitDegreesPerPixel;
  camera.position = rotate_about(camera.position, f, left, elevation);
  camera.view_up = rotate_about(camera.view_up, Vec3d{}, left, elevation);
  camera.view_up = camera.frame().v;
  return camera;
}

Camera pan(Camera camera, double dx, double dy) {
  const double pixel = camera.pixel_footprint(length(camera.focal_point - camera.position));
  const Camera::Frame frame = camera.frame();
  const Vec3d shift = (frame.u * -dx + frame.v * -dy) * pixel;
  camera.position = camera.position + shift;
  camera.focal_point = camera.focal_point + shift;
  return camera;
}

Camera dolly(Camera camera, double factor) {
  if (!(factor > 0)) return camera;
  if (camera.parallel_projection) {
    camera.parallel_scale /= factor;
    return camera;
  }
  const Vec3d to_focal = camera.focal_point - camera.position;
  const double distance = length(to_focal) / factor;
  camera.position = camera.focal_point - normalize(to_focal) * distance;
  return camera;
}

Camera frame_bounds(Camera camera, const WorldBounds& bounds) {
  constexpr double kViewAngle = 30;
  const Vec3d back = normalize(camera.position - camera.focal_point);
  const Vec3d diagonal = bounds.diagonal();
  const double diagonal2 = dot(diagonal, diagonal);
  const double radius = std::sqrt(diagonal2 == 0 ? 1.0 : diagonal2) * 0.5;
  const double aspect = camera.viewport_width / camera.viewport_height;
  double angle = kViewAngle * std::numbers::pi / 180.0;
  double parallel_scale = radius;
  if (aspect < 1) {
    // Taller than wide: the horizontal angle is the narrower one.
    angle = 2 * std::atan(std::tan(angle / 2) * aspect);
    parallel_scale /= aspect;
  }
  const double distance = radius / std::sin(angle / 2);
  const Vec3d up = camera.view_up;
  if (std::abs(dot(up, back)) > 0.999) camera.view_up = {-up.z, up.x, up.y};
  camera.view_angle = kViewAngle;
  camera.focal_point = bounds.center();
  camera.position = camera.focal_point + back * distance;
  camera.parallel_scale = parallel_scale;
  return camera;
}

Camera standard_view(Camera camera, StandardView view, const WorldBounds& bounds) {
  Vec3d direction{0, 0, 1}, up{0, 1, 0};
  switch (view) {
    case StandardView::front:
      break;
    case StandardView::back:
      direction = {0, 0, -1};
      break;
    case StandardView::right:
      direction = {1, 0, 0};
      break;
    case StandardView::left:
      direction = {-1, 0, 0};
      break;
    case StandardView::top:
      direction = {0, 1, 0}, up = {0, 0, -1};
      break;
    case StandardView::bottom:
      direction = {0, -1, 0}, up = {0, 0, 1};
      break;
  }
  camera.focal_point = bounds.empty() ? Vec3d{} : bounds.center();
  camera.position = camera.focal_point + direction;
  camera.view_up = up;
  return camera;
}

}  // namespace sketch
