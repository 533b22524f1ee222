// SPDX-License-Identifier: BSD-3-Clause
#include "sketch/strokes/bezier.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace sketch {

std::array<double, 4> bernstein3(double t) {
  const double s = 1 - t;
  return {s * s * s, 3 * s * s * t, 3 * s * t * t, t * t * t};
}

double bezier_value(const std::array<double, 4>& c, double t) {
  const auto b = bernstein3(t);
  return c[0] * b[0] + c[1] * b[1] + c[2] * b[2] + c[3] * b[3];
}

Vec3d CubicBezier::at(double t) const {
  const auto b = bernstein3(t);
  return p[0] * b[0] + p[1] * b[1] + p[2] * b[2] + p[3] * b[3];
}

Vec3d CubicBezier::derivative(double t) const {
  const double s = 1 - t;
  return (p[1] - p[0]) * (3 * s * s) + (p[2] - p[1]) * (6 * s * t) + (p[3] - p[2]) * (3 * t * t);
}

Vec3d CubicBezier::second_derivative(double t) const {
  return (p[2] - p[1] * 2.0 + p[0]) * (6 * (1 - t)) + (p[3] - p[2] * 2.0 + p[1]) * (6 * t);
}

namespace {

// 5-point Gauss–Legendre nodes and weights on [-1, 1].
constexpr double kNodes[5] = {0.0, -0.5384693101056831, 0.5384693101056831, -0.9061798459386640,
                              0.9061798459386640};
constexpr double kWeights[5] = {0.5688888888888889, 0.4786286704993665, 0.4786286704993665,
                                0.2369268850561891, 0.2369268850561891};

double speed_integral(const CubicBezier& c, double a, double b) {
  constexpr int kPieces = 16;
  const double h = (b - a) / kPieces;
  double total = 0;
  for (int k = 0; k < kPieces; ++k) {
    const double mid = a + h * (k + 0.5);
    for (int i = 0; i < 5; ++i)
      total += kWeights[i] * length(c.derivative(mid + 0.5 * h * kNodes[i]));
  }
  return total * 0.5 * h;
}

}  // namespace

double CubicBezier::length() const {
  return speed_integral(*this, 0, 1);
}

double CubicBezier::length_to(double t) const {
  return speed_integral(*this, 0, t);
}

double CubicBezier::closest_parameter(const Vec3d& q) const {
  // Sample, then polish every local minimum of the sampled distance by Newton's method on
  // (B(t) - q) . B'(t) = 0: a segment can pass near q more than once.
  constexpr int kSamples = 64;
  std::array<double, kSamples + 1> d2{};
  for (int i = 0; i <= kSamples; ++i) {
    const Vec3d d = at(static_cast<double>(i) / kSamples) - q;
    d2[i] = dot(d, d);
  }
  double best_t = 0, best_d = std::numeric_limits<double>::infinity();
  for (int i = 0; i <= kSamples; ++i) {
    const bool local_min = (i == 0 || d2[i] <= d2[i - 1]) && (i == kSamples || d2[i] <= d2[i + 1]);
    if (!local_min) continue;
    double t = static_cast<double>(i) / kSamples;
    for (int it = 0; it < 20; ++it) {
      const Vec3d d = at(t) - q, d1 = derivative(t), d2t = second_derivative(t);
      const double f = dot(d, d1), df = dot(d1, d1) + dot(d, d2t);
      if (!(df > 0)) break;
      const double next = std::clamp(t - f / df, 0.0, 1.0);
      const bool done = std::abs(next - t) < 1e-15;
      t = next;
      if (done) break;
    }
    const Vec3d d = at(t) - q;
    const double dist = std::min(dot(d, d), d2[i]);
    if (dist < best_d) {
      best_d = dist;
      best_t = dot(d, d) <= d2[i] ? t : static_cast<double>(i) / kSamples;
    }
  }
  return best_t;
}

}  // namespace sketch
