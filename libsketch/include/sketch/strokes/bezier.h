// SPDX-License-Identifier: BSD-3-Clause
// Cubic Bézier segments in 3D.
#pragma once

#include <array>

#include "sketch/geometry/vec.h"

namespace sketch {

struct CubicBezier {
  std::array<Vec3d, 4> p;

  Vec3d at(double t) const;
  Vec3d derivative(double t) const;         ///< dB/dt
  Vec3d second_derivative(double t) const;  ///< d²B/dt²
  /// Arc length (Gauss–Legendre quadrature over subintervals; relative error far below 1e-9
  /// for segments a fitter produces).
  double length() const;
  /// Arc length from t = 0 to `t`.
  double length_to(double t) const;
  /// Parameter of the point of the segment closest to `q` (sampling then Newton).
  double closest_parameter(const Vec3d& q) const;
  bool operator==(const CubicBezier&) const = default;
};

/// The cubic Bernstein basis at t: B0..B3.
std::array<double, 4> bernstein3(double t);

/// A scalar cubic Bézier (pressure along a segment): sum c_i B_i(t).
double bezier_value(const std::array<double, 4>& c, double t);

}  // namespace sketch
