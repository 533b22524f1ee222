// SPDX-License-Identifier: BSD-3-Clause
#include "sketch/strokes/resample.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace sketch {

double polyline_length(const std::vector<PolylinePoint>& points) {
  double total = 0;
  for (std::size_t i = 1; i < points.size(); ++i)
    total += length(points[i].position - points[i - 1].position);
  return total;
}

std::vector<PolylinePoint> resample_by_arc_length(const std::vector<PolylinePoint>& points,
                                                  double spacing) {
  if (!(spacing > 0) || !std::isfinite(spacing))
    throw std::invalid_argument("resample_by_arc_length: spacing must be positive");
  // Drop consecutive duplicates first: they carry no direction.
  std::vector<PolylinePoint> clean;
  clean.reserve(points.size());
  for (const PolylinePoint& p : points)
    if (clean.empty() || !(p.position == clean.back().position)) clean.push_back(p);
  if (clean.size() <= 1) return clean;

  const double total = polyline_length(clean);
  const std::size_t steps = static_cast<std::size_t>(std::ceil(total / spacing));
  const double step = total / static_cast<double>(steps);
  std::vector<PolylinePoint> out;
  out.reserve(steps + 1);
  out.push_back(clean.front());
  std::size_t edge = 1;
  double edge_start = 0;  // arc length at clean[edge - 1]
  double edge_length = length(clean[1].position - clean[0].position);
  for (std::size_t k = 1; k < steps; ++k) {
    const double s = step * static_cast<double>(k);
    while (edge + 1 < clean.size() && edge_start + edge_length < s) {
      edge_start += edge_length;
      ++edge;
      edge_length = length(clean[edge].position - clean[edge - 1].position);
    }
    const double f = edge_length > 0 ? std::clamp((s - edge_start) / edge_length, 0.0, 1.0) : 0.0;
    const PolylinePoint& a = clean[edge - 1];
    const PolylinePoint& b = clean[edge];
    out.push_back(
        {a.position + (b.position - a.position) * f, a.pressure + (b.pressure - a.pressure) * f});
  }
  out.push_back(clean.back());
  return out;
}

}  // namespace sketch
