// SPDX-License-Identifier: BSD-3-Clause
#include "sketch/strokes/smoothing.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace sketch {

std::vector<PolylinePoint> smooth_polyline(std::vector<PolylinePoint> points, int passes,
                                           const std::vector<std::size_t>& pinned) {
  if (points.size() < 3) return points;
  std::vector<char> fixed(points.size(), 0);
  fixed.front() = fixed.back() = 1;
  for (std::size_t i : pinned)
    if (i < fixed.size()) fixed[i] = 1;
  std::vector<PolylinePoint> next = points;
  for (int pass = 0; pass < passes; ++pass) {
    for (std::size_t i = 1; i + 1 < points.size(); ++i) {
      if (fixed[i]) continue;
      const PolylinePoint &a = points[i - 1], &b = points[i], &c = points[i + 1];
      next[i].position = (a.position + b.position * 2.0 + c.position) * 0.25;
      next[i].pressure = (a.pressure + 2.0 * b.pressure + c.pressure) * 0.25;
    }
    points.swap(next);
    next = points;
  }
  return points;
}

std::vector<std::size_t> find_corners(const std::vector<PolylinePoint>& points, double angle_deg,
                                      std::size_t reach) {
  std::vector<std::size_t> corners;
  if (reach == 0 || points.size() < 2 * reach + 1) return corners;
  const double limit = std::cos(angle_deg * std::numbers::pi / 180.0);
  // cos of the turn at each point; 1 where it cannot be measured.
  std::vector<double> turn(points.size(), 1.0);
  for (std::size_t i = reach; i + reach < points.size(); ++i) {
    const Vec3d in = points[i].position - points[i - reach].position;
    const Vec3d out = points[i + reach].position - points[i].position;
    const double li = length(in), lo = length(out);
    if (li > 0 && lo > 0) turn[i] = dot(in, out) / (li * lo);
  }
  for (std::size_t i = reach; i + reach < points.size(); ++i) {
    if (turn[i] >= limit) continue;
    // Only the sharpest point of the run of sharp points within `reach`.
    bool sharpest = true;
    for (std::size_t j = i - reach; j <= i + reach && sharpest; ++j)
      if (j != i && (turn[j] < turn[i] || (turn[j] == turn[i] && j < i))) sharpest = false;
    if (sharpest) corners.push_back(i);
  }
  return corners;
}

}  // namespace sketch
