// SPDX-License-Identifier: BSD-3-Clause
// Pressure curves: the response from normalised device pressure (0..1) to stroke pressure (0..1).
#pragma once

#include <array>
#include <string>
#include <string_view>

namespace sketch::tablet {

class PressureCurve {
 public:
  enum class Kind { identity, gamma, bezier };

  /// The identity.
  PressureCurve() = default;
  /// p^gamma: gamma < 1 makes light pressure heavier, > 1 lighter. Throws std::invalid_argument
  /// unless gamma > 0 and finite.
  static PressureCurve gamma(double gamma);
  /// A cubic Bézier from (0,0) to (1,1) with control points (x1,y1) and (x2,y2), the curve
  /// editors of tablet drivers use; x1, x2 must be in 0..1 (so x(t) is monotonic), y1, y2 are
  /// clamped to 0..1. Throws std::invalid_argument otherwise.
  static PressureCurve bezier(double x1, double y1, double x2, double y2);

  /// The curved pressure; input is clamped to 0..1, and so is the result.
  double operator()(double pressure) const;

  Kind kind() const { return kind_; }
  /// The exponent of a gamma curve (1 for the others).
  double exponent() const { return gamma_; }
  /// The Bézier's inner control points {x1, y1, x2, y2}; for the identity and gamma curves,
  /// those of the straight line, (1/3, 1/3) and (2/3, 2/3).
  std::array<double, 4> control_points() const;

  /// The curve as one line of text, for settings files: "identity", "gamma G" or
  /// "bezier X1 Y1 X2 Y2", numbers in the shortest form that reads back to the same double.
  std::string to_string() const;
  /// The inverse of to_string() (spaces or tabs between the fields, any amount); throws
  /// std::invalid_argument saying what is wrong for any other text or out-of-range values.
  static PressureCurve from_string(std::string_view text);

  bool operator==(const PressureCurve&) const = default;

 private:
  Kind kind_ = Kind::identity;
  double gamma_ = 1;
  double x1_ = 0, y1_ = 0, x2_ = 1, y2_ = 1;
};

}  // namespace sketch::tablet
