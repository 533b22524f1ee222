// SPDX-License-Identifier: GPL-3.0-or-later
#include "app_test_support.h"

#include <cmath>
#include <fstream>

#include "sketch/bvh/mesh_bvh.h"

namespace sketch::testing {

QString write_unit_sphere(const QString& path, int rings, int segments) {
  std::ofstream out(path.toStdString());
  out << "OFF\n" << 2 + (rings - 1) * segments << " " << 2 * segments * (rings - 1) << " 0\n";
  out << "0 0 1\n";
  for (int r = 1; r < rings; ++r)
    for (int s = 0; s < segments; ++s) {
      const double th = M_PI * r / rings, ph = 2 * M_PI * s / segments;
      out << std::sin(th) * std::cos(ph) << " " << std::sin(th) * std::sin(ph) << " "
          << std::cos(th) << "\n";
    }
  out << "0 0 -1\n";
  auto ring = [&](int r, int s) { return 1 + (r - 1) * segments + s % segments; };
  const int south = 1 + (rings - 1) * segments;
  for (int s = 0; s < segments; ++s)
    out << "3 0 " << ring(1, s) << " " << ring(1, s + 1) << "\n";
  for (int r = 1; r + 1 < rings; ++r)
    for (int s = 0; s < segments; ++s) {
      out << "3 " << ring(r, s) << " " << ring(r + 1, s) << " " << ring(r + 1, s + 1) << "\n";
      out << "3 " << ring(r, s) << " " << ring(r + 1, s + 1) << " " << ring(r, s + 1) << "\n";
    }
  for (int s = 0; s < segments; ++s)
    out << "3 " << ring(rings - 1, s) << " " << south << " " << ring(rings - 1, s + 1) << "\n";
  return path;
}

QString stroke_off_mesh(const TriangleMesh& mesh, const DrawnStroke& s, int at_least,
                        double radius_tolerance) {
  int placed = 0;
  for (std::size_t i = 0; i < s.stroke.samples.size(); ++i) {
    const auto& hit = s.projection.points[i];
    if (!hit) continue;
    ++placed;
    const PenSample& p = s.stroke.samples[i];
    const RayD ray = s.stroke.camera.ray(p.x, p.y);
    const auto truth = closest_hit_brute_force(mesh, ray.to_float());
    const QString at = QString("sample %1: ").arg(i);
    if (!truth) return at + "placed, but its ray hits no triangle";
    if (static_cast<std::uint32_t>(hit->triangle) != truth->triangle)
      return at +
             QString("triangle %1, brute force says %2").arg(hit->triangle).arg(truth->triangle);
    if (!(length(hit->point - ray.at(truth->t)) < 1e-5)) return at + "point is not the ray's hit";
    if (!(std::abs(length(hit->point) - 1.0) < radius_tolerance))
      return at + "point is off the sphere";
  }
  if (placed < at_least)
    return QString("%1 samples placed, expected at least %2").arg(placed).arg(at_least);
  return {};
}

}  // namespace sketch::testing
