// SPDX-License-Identifier: BSD-3-Clause
// Drawing planes: an infinite plane through a point, or a bounded rectangle on it.
#pragma once

#include <optional>

#include "sketch/geometry/ray.h"
#include "sketch/geometry/vec.h"

namespace sketch {

struct DrawingPlane {
  Vec3d point{0, 0, 0};
  Vec3d normal{0, 0, 1};  ///< need not be unit length; must not be zero
  /// Bounded planes: a rectangle centred on `point`, `u_axis` in the plane giving the width
  /// direction; half_width/half_height <= 0 mean unbounded.
  Vec3d u_axis{1, 0, 0};
  double half_width = 0;
  double half_height = 0;

  bool bounded() const { return half_width > 0 && half_height > 0; }
  bool operator==(const DrawingPlane&) const = default;
  /// Unit in-plane axes (u along u_axis projected into the plane, v = n x u).
  void axes(Vec3d& u, Vec3d& v) const;
};

/// Ray parameter t > 0 where the ray meets the plane (or its rectangle), if it does.
/// A ray parallel to the plane misses, also when it lies in it.
std::optional<double> intersect_plane(const RayD& ray, const DrawingPlane& plane);

}  // namespace sketch

#include <span>

namespace sketch {

/// The least-squares plane through `points` (the normal is the direction of least spread:
/// the smallest eigenvector of their covariance), through their centroid. Unbounded. Throws
/// std::invalid_argument for fewer than 3 points or points that are all (nearly) collinear.
DrawingPlane fit_plane(std::span<const Vec3d> points);

}  // namespace sketch
