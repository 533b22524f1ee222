#include "sketch/tablet/pressure_curve.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace sketch::tablet {

PressureCurve PressureCurve::gamma(double gamma) {
  if (!(gamma > 0) || !std::isfinite(gamma))
    throw std::invalid_argument("pressure gamma must be positive and finite");
  PressureCurve c;
  c.kind_ = Kind::gamma;
  c.gamma_ = gamma;
  return c;
}

PressureCurve PressureCurve::bezier(double x1, double y1, double x2, double y2) {
  auto in01 = [](double v) { return v >= 0 && v <= 1; };
  if (!in01(x1) || !in01(x2))
    throw std::invalid_argument("pressure curve control points need x in 0..1");
  if (!std::isfinite(y1) || !std::isfinite(y2))
    throw std::invalid_argument("pressure curve control points need finite y");
  PressureCurve c;
  c.kind_ = Kind::bezier;
  c.x1_ = x1;
  c.y1_ = std::clamp(y1, 0.0, 1.0);
  c.x2_ = x2;
  c.y2_ = std::clamp(y2, 0.0, 1.0);
  return c;
}

namespace {

double cubic(double t, double p1, double p2) {
  const double s = 1 - t;
  return 3 * s * s * t * p1 + 3 * s * t * t * p2 + t * t * t;
}

}  // namespace

double PressureCurve::operator()(double p) const {
  p = std::isnan(p) ? 0.0 : std::clamp(p, 0.0, 1.0);
  switch (kind_) {
    case Kind::identity:
      return p;
    case Kind::gamma:
      return std::clamp(std::pow(p, gamma_), 0.0, 1.0);
    case Kind::bezier: {
      // x(t) is non-decreasing for x1, x2 in 0..1: bisection finds t with x(t) = p.
      double lo = 0, hi = 1;
      for (int i = 0; i < 60; ++i) {
        const double mid = (lo + hi) / 2;
        (cubic(mid, x1_, x2_) < p ? lo : hi) = mid;
      }
      return std::clamp(cubic((lo + hi) / 2, y1_, y2_), 0.0, 1.0);
    }
  }
  return p;
}

}  // namespace sketch::tablet
