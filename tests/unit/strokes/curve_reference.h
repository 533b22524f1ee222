// SPDX-License-Identifier: BSD-3-Clause
// What the exports must hold, worked out here from a curve's control points and the documented
// contract, not through libsketch's own evaluation (evaluate_curve, ExportOptions):
// docs/strokes.md, "Exports": "The curve of each piece is evaluated at 8 steps per Bézier segment
// (plus its end)". A piece of n segments therefore has n * 8 + 1 points: segment j of the piece
// at t = i / 8, i = 0..8 for its first segment and i = 1..8 for the others (each later segment
// starts where the one before ends).
#pragma once

#include <array>
#include <cstddef>
#include <vector>

#include "sketch/geometry/vec.h"
#include "sketch/strokes/curve.h"

namespace sketch::testing {

/// docs/strokes.md, "Exports".
inline constexpr int kDocumentedStepsPerSegment = 8;

struct ReferencePoint {
  Vec3d position;
  double pressure = 0;
};

/// Bernstein form of a cubic: (1-t)^3 c0 + 3 (1-t)^2 t c1 + 3 (1-t) t^2 c2 + t^3 c3.
template <typename T>
T cubic_bernstein(const std::array<T, 4>& c, double t) {
  const double s = 1 - t;
  return c[0] * (s * s * s) + c[1] * (3 * s * s * t) + c[2] * (3 * s * t * t) + c[3] * (t * t * t);
}

/// The points of each piece of `curve` at `steps` steps per segment, plus the piece's end.
inline std::vector<std::vector<ReferencePoint>> reference_curve_points(
    const Curve3D& curve, int steps = kDocumentedStepsPerSegment) {
  std::vector<std::vector<ReferencePoint>> pieces;
  std::size_t next = 0;
  for (const std::size_t count : curve.piece_segments) {
    std::vector<ReferencePoint> piece;
    for (std::size_t j = 0; j < count; ++j) {
      const FittedSegment& seg = curve.segments.at(next + j);
      for (int i = j == 0 ? 0 : 1; i <= steps; ++i) {
        const double t = static_cast<double>(i) / steps;
        piece.push_back({cubic_bernstein(seg.curve.p, t), cubic_bernstein(seg.pressure, t)});
      }
    }
    next += count;
    pieces.push_back(std::move(piece));
  }
  return pieces;
}

/// The number of points the contract gives: segments * steps + 1 for each piece.
inline std::size_t reference_point_count(const Curve3D& curve,
                                         int steps = kDocumentedStepsPerSegment) {
  std::size_t n = 0;
  for (const std::size_t segments : curve.piece_segments)
    n += segments * static_cast<std::size_t>(steps) + 1;
  return n;
}

/// True when `a` and `b` agree to rounding (the exports print doubles that read back exactly;
/// the evaluation orders differ by a few ulps).
inline bool same_point(const Vec3d& a, const Vec3d& b) {
  return length(a - b) <= 1e-12 * (1 + length(b));
}

}  // namespace sketch::testing
