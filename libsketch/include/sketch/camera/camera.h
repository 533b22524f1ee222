// SPDX-License-Identifier: BSD-3-Clause
// The camera contract of DESIGN.md: vtkCamera parameters, display coordinates in pixels with the
// origin at the viewport's bottom-left corner, and the ray through any display point.
#pragma once

#include "sketch/geometry/ray.h"
#include "sketch/geometry/vec.h"

namespace sketch {

struct Camera {
  Vec3d position{0, 0, 1};
  Vec3d focal_point{0, 0, 0};
  Vec3d view_up{0, 1, 0};
  double view_angle = 30.0;  ///< vertical, degrees (vtkCamera::GetViewAngle)
  bool parallel_projection = false;
  double parallel_scale = 1.0;  ///< half the viewport height in world units (parallel only)
  double viewport_width = 300;  ///< pixels
  double viewport_height = 300;

  /// The camera frame: w looks at the focal point, u to the right, v up.
  struct Frame {
    Vec3d u, v, w;
  };
  Frame frame() const;

  /// Ray through display point (x, y): origin at the eye (perspective) or on the view plane
  /// through the position (parallel); direction of unit length. For many points, CameraRays.
  RayD ray(double x, double y) const;

  /// World point -> display coordinates (x, y) and its depth along w. Inverse of ray().
  Vec3d to_display(const Vec3d& world) const;

  /// World size of one pixel at distance `depth` along the view direction.
  double pixel_footprint(double depth) const;

  /// Throws std::invalid_argument naming the first bad field.
  void validate() const;
};

/// The rays of one camera through many display points (a stroke's samples): the frame and the
/// view angle's tangent are computed once. ray(x, y) equals Camera::ray(x, y) bit for bit.
class CameraRays {
 public:
  explicit CameraRays(const Camera& camera);
  RayD ray(double x, double y) const;
  const Camera& camera() const { return camera_; }
  const Camera::Frame& frame() const { return frame_; }

 private:
  Camera camera_;
  Camera::Frame frame_;
  double aspect_;
  double tan_half_angle_;
};

}  // namespace sketch
