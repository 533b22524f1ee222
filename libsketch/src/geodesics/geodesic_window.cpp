// SPDX-License-Identifier: BSD-3-Clause
#include "sketch/geodesics/geodesic_window.h"

#include <algorithm>
#include <cmath>

#include "sketch/bvh/closest_point.h"

namespace sketch {
namespace {

/// Distance from p to the box (0 inside).
double box_distance(const Vec3d& p, const Vec3d& lo, const Vec3d& hi) {
  const double dx = std::max({lo.x - p.x, 0.0, p.x - hi.x});
  const double dy = std::max({lo.y - p.y, 0.0, p.y - hi.y});
  const double dz = std::max({lo.z - p.z, 0.0, p.z - hi.z});
  return std::sqrt(dx * dx + dy * dy + dz * dz);
}

}  // namespace

std::vector<std::uint32_t> ellipsoid_window(const TriangleMesh& mesh, const Vec3d& a,
                                            const Vec3d& b, double L) {
  std::vector<std::uint32_t> out;
  for (std::size_t k = 0; k < mesh.triangles.size(); ++k) {
    const auto& t = mesh.triangles[k];
    if (t[0] >= mesh.positions.size() || t[1] >= mesh.positions.size() ||
        t[2] >= mesh.positions.size())
      continue;
    const Vec3d p0(mesh.positions[t[0]]), p1(mesh.positions[t[1]]), p2(mesh.positions[t[2]]);
    // The box first: its distances are lower bounds of the triangle's, and cheap.
    const Vec3d lo(std::min({p0.x, p1.x, p2.x}), std::min({p0.y, p1.y, p2.y}),
                   std::min({p0.z, p1.z, p2.z}));
    const Vec3d hi(std::max({p0.x, p1.x, p2.x}), std::max({p0.y, p1.y, p2.y}),
                   std::max({p0.z, p1.z, p2.z}));
    if (!(box_distance(a, lo, hi) + box_distance(b, lo, hi) <= L)) continue;
    if (!triangle_usable(mesh, k)) continue;
    const double da = std::sqrt(closest_on_triangle(a, p0, p1, p2).distance2);
    const double db = std::sqrt(closest_on_triangle(b, p0, p1, p2).distance2);
    if (da + db <= L) out.push_back(static_cast<std::uint32_t>(k));
  }
  return out;
}

double whole_mesh_bound(const TriangleMesh& mesh, const Vec3d& a, const Vec3d& b) {
  // |x - a| + |x - b| is convex, so its largest value over the box is at a corner.
  double reach = 0;
  const BBox box = mesh.bounds();
  for (int c = 0; c < 8; ++c) {
    const Vec3d corner((c & 1) ? box.upper.x : box.lower.x, (c & 2) ? box.upper.y : box.lower.y,
                       (c & 4) ? box.upper.z : box.lower.z);
    reach = std::max(reach, length(corner - a) + length(corner - b));
  }
  return reach;
}

std::int64_t SubMesh::local_triangle(std::int64_t whole) const {
  if (whole < 0 || static_cast<std::size_t>(whole) >= local_of_.size()) return -1;
  return local_of_[static_cast<std::size_t>(whole)];
}

SubMesh sub_mesh(const TriangleMesh& mesh, std::span<const std::uint32_t> triangles) {
  SubMesh out;
  out.mesh.origin = mesh.origin;
  out.local_of_.assign(mesh.triangles.size(), -1);
  std::vector<std::uint32_t> vertex(mesh.positions.size(), 0xffffffffu);
  out.mesh.triangles.reserve(triangles.size());
  out.triangle_of.reserve(triangles.size());
  for (std::uint32_t k : triangles) {
    std::array<std::uint32_t, 3> t = mesh.triangles[k];
    for (std::uint32_t& v : t) {
      if (vertex[v] == 0xffffffffu) {
        vertex[v] = static_cast<std::uint32_t>(out.mesh.positions.size());
        out.mesh.positions.push_back(mesh.positions[v]);
      }
      v = vertex[v];
    }
    out.local_of_[k] = static_cast<std::int64_t>(out.mesh.triangles.size());
    out.mesh.triangles.push_back(t);
    out.triangle_of.push_back(k);
  }
  return out;
}

}  // namespace sketch
