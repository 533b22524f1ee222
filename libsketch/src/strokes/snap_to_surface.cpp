// SPDX-License-Identifier: BSD-3-Clause
// Scene::snap: the nearest point of the scene's meshes to a world point.
#include <cmath>
#include <numbers>

#include "sketch/strokes/scene.h"

#include "sketch/geodesics/mesh_point.h"

namespace sketch {

std::optional<SnappedPoint> Scene::snap(const Vec3d& point, const SnapOptions& options) const {
  std::optional<SnappedPoint> best;
  if (!is_finite(point) || !(options.max_distance >= 0)) return best;
  const bool by_normal = dot(options.normal, options.normal) > 0;
  const Vec3d wanted = by_normal ? normalize(options.normal) : Vec3d{};
  const double min_cos = std::cos(options.max_normal_angle_deg * std::numbers::pi / 180);
  double limit = options.max_distance;
  for (int i = 0; i < surface_count(); ++i) {
    const Surface& s = surfaces_[static_cast<std::size_t>(i)];
    if (s.kind != SurfaceKind::mesh || !options.filter.allows(i, s.kind)) continue;
    // A similarity scales every distance by the cube root of its determinant; the bound in
    // the mesh's frame is the world's over that (a little wider, so rounding loses nothing).
    const double scale = std::cbrt(std::abs(s.placement.determinant()));
    const double local_limit = std::isfinite(limit) ? limit / scale * (1 + 1e-9) : limit;
    const TriangleMesh& mesh = *s.mesh;
    auto faces_the_way = [&](std::uint32_t k) {
      const auto& t = mesh.triangles[k];
      const Vec3d v0(mesh.positions[t[0]]), v1(mesh.positions[t[1]]), v2(mesh.positions[t[2]]);
      const Vec3d n = s.placement.apply_normal(cross(v1 - v0, v2 - v0));
      const double len = length(n);
      return len > 0 && std::abs(dot(n, wanted)) >= min_cos * len;
    };
    const auto found =
        by_normal ? s.bvh->closest_point(s.inverse.apply_point(point), local_limit, faces_the_way)
                  : s.bvh->closest_point(s.inverse.apply_point(point), local_limit);
    if (!found) continue;
    SnappedPoint snapped{
        world_hit(*s.mesh, {found->triangle, found->b1, found->b2}, s.placement, i), 0};
    snapped.residual = length(snapped.hit.point - point);
    if (snapped.residual > options.max_distance) continue;
    // Strictly nearer only: of equally near points the lower surface keeps its place.
    if (best && !(snapped.residual < best->residual)) continue;
    if (dot(snapped.hit.normal, point - snapped.hit.point) < 0)
      snapped.hit.normal = -snapped.hit.normal;
    best = snapped;
    limit = std::min(limit, snapped.residual);
  }
  return best;
}

}  // namespace sketch
