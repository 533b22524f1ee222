// Pressure curves: the response from normalised device pressure (0..1) to stroke pressure (0..1).
#pragma once

namespace sketch::tablet {

class PressureCurve {
 public:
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

 private:
  enum class Kind { identity, gamma, bezier };
  Kind kind_ = Kind::identity;
  double gamma_ = 1;
  double x1_ = 0, y1_ = 0, x2_ = 1, y2_ = 1;
};

}  // namespace sketch::tablet
