// SPDX-License-Identifier: BSD-3-Clause
#include "sketch/camera/camera.h"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace sketch {
namespace {

double half_angle_tan(double view_angle_deg) {
  return std::tan(view_angle_deg * std::numbers::pi / 360.0);
}

}  // namespace

Camera::Frame Camera::frame() const {
  Frame f;
  f.w = normalize(focal_point - position);
  f.u = normalize(cross(f.w, view_up));
  f.v = cross(f.u, f.w);
  return f;
}

RayD Camera::ray(double x, double y) const {
  return CameraRays(*this).ray(x, y);
}

CameraRays::CameraRays(const Camera& camera)
    : camera_(camera),
      frame_(camera.frame()),
      aspect_(camera.viewport_width / camera.viewport_height),
      tan_half_angle_(half_angle_tan(camera.view_angle)) {}

RayD CameraRays::ray(double x, double y) const {
  const Camera& c = camera_;
  const Camera::Frame& f = frame_;
  const double nx = 2.0 * x / c.viewport_width - 1.0;
  const double ny = 2.0 * y / c.viewport_height - 1.0;
  if (c.parallel_projection) {
    return {c.position + f.u * (nx * c.parallel_scale * aspect_) + f.v * (ny * c.parallel_scale),
            f.w};
  }
  const double h = tan_half_angle_;
  return {c.position, normalize(f.w + f.u * (nx * h * aspect_) + f.v * (ny * h))};
}

Vec3d Camera::to_display(const Vec3d& world) const {
  const Frame f = frame();
  const Vec3d d = world - position;
  const double depth = dot(d, f.w);
  const double aspect = viewport_width / viewport_height;
  double nx, ny;
  if (parallel_projection) {
    nx = dot(d, f.u) / (parallel_scale * aspect);
    ny = dot(d, f.v) / parallel_scale;
  } else {
    const double h = half_angle_tan(view_angle);
    nx = dot(d, f.u) / (depth * h * aspect);
    ny = dot(d, f.v) / (depth * h);
  }
  return {(nx + 1.0) * 0.5 * viewport_width, (ny + 1.0) * 0.5 * viewport_height, depth};
}

double Camera::pixel_footprint(double depth) const {
  if (parallel_projection) return 2.0 * parallel_scale / viewport_height;
  return 2.0 * depth * half_angle_tan(view_angle) / viewport_height;
}

void Camera::validate() const {
  auto fail = [](const std::string& what) { throw std::invalid_argument("camera: " + what); };
  if (!is_finite(position) || !is_finite(focal_point) || !is_finite(view_up))
    fail("position, focal_point and view_up must be finite");
  const Vec3d w = focal_point - position;
  if (dot(w, w) == 0) fail("focal_point equals position");
  if (length(cross(w, view_up)) <= 1e-12 * length(w) * length(view_up))
    fail("view_up is zero or parallel to the view direction");
  if (!(viewport_width > 0) || !(viewport_height > 0) || !std::isfinite(viewport_width) ||
      !std::isfinite(viewport_height))
    fail("viewport must be two positive numbers");
  if (parallel_projection) {
    if (!(parallel_scale > 0) || !std::isfinite(parallel_scale))
      fail("parallel_scale must be positive");
  } else if (!(view_angle > 0 && view_angle < 180)) {
    fail("view_angle must be in (0, 180) degrees");
  }
}

}  // namespace sketch
