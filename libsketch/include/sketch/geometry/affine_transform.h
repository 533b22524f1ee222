// SPDX-License-Identifier: BSD-3-Clause
// Affine transforms of 3D space: where a mesh sits in the world (rotation, scale, shear and
// translation; no projection).
#pragma once

#include <array>

#include "sketch/geometry/vec.h"

namespace sketch {

/// p_world = A p_local + b, stored as the top three rows of a row-major 4x4 matrix
/// (m[4*r + c]); the bottom row is always 0 0 0 1.
struct AffineTransform {
  std::array<double, 12> m{1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0};

  static AffineTransform identity() { return {}; }
  static AffineTransform translation(const Vec3d& t);
  /// Rotation by `degrees` about the unit-or-not `axis` through the origin (right-handed).
  static AffineTransform rotation(const Vec3d& axis, double degrees);
  static AffineTransform scaling(double s);

  Vec3d apply_point(const Vec3d& p) const;
  Vec3d apply_vector(const Vec3d& v) const;
  /// Normals transform by the inverse transpose of A; the result is not normalised.
  Vec3d apply_normal(const Vec3d& n) const;
  /// this * other: apply `other` first, then this.
  AffineTransform operator*(const AffineTransform& other) const;
  /// Throws std::invalid_argument when A is singular or not finite.
  AffineTransform inverse() const;
  double determinant() const;
  bool is_identity() const { return *this == AffineTransform{}; }
  bool operator==(const AffineTransform&) const = default;
};

}  // namespace sketch
