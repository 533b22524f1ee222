// SPDX-License-Identifier: BSD-3-Clause
#include "sketch/geodesics/mesh_point.h"

namespace sketch {

Vec3d local_position(const TriangleMesh& mesh, const MeshPoint& p) {
  const auto& t = mesh.triangles[static_cast<std::size_t>(p.triangle)];
  const Vec3d p0(mesh.positions[t[0]]), p1(mesh.positions[t[1]]), p2(mesh.positions[t[2]]);
  return p0 * (1 - p.b1 - p.b2) + p1 * p.b1 + p2 * p.b2;
}

SurfaceHit world_hit(const TriangleMesh& mesh, const MeshPoint& p, const AffineTransform& placement,
                     int surface) {
  const auto& t = mesh.triangles[static_cast<std::size_t>(p.triangle)];
  const Vec3d p0(mesh.positions[t[0]]), p1(mesh.positions[t[1]]), p2(mesh.positions[t[2]]);
  SurfaceHit hit;
  hit.surface = surface;
  hit.triangle = p.triangle;
  hit.b1 = p.b1;
  hit.b2 = p.b2;
  hit.point = placement.apply_point(local_position(mesh, p));
  const Vec3d n = placement.apply_normal(cross(p1 - p0, p2 - p0));
  const double len = length(n);
  hit.normal = len > 0 ? n / len : Vec3d{0, 0, 0};  // a degenerate triangle has none
  return hit;
}

}  // namespace sketch
