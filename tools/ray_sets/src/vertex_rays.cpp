// SPDX-License-Identifier: GPL-3.0-or-later
// Rays aimed exactly at vertices that two or more usable triangles share.
#include "aiming.h"
#include "ray_sets/ray_set.h"
#include "sampling.h"

namespace sketch::rays {

RaySet vertex_rays(const TriangleMesh& mesh, std::size_t count, std::uint64_t seed) {
  RaySet set;
  set.kind = RayKind::vertex;
  std::vector<Vec3d> normal(mesh.positions.size());
  std::vector<int> uses(mesh.positions.size(), 0);
  for (std::uint32_t k = 0; k < mesh.triangle_count(); ++k) {
    if (!triangle_usable(mesh, k)) continue;
    for (std::uint32_t v : mesh.triangles[k]) {
      normal[v] += detail::triangle_normal(mesh, k);
      ++uses[v];
    }
  }
  std::vector<std::uint32_t> shared;
  for (std::uint32_t v = 0; v < mesh.positions.size(); ++v)
    if (uses[v] >= 2) shared.push_back(v);
  if (shared.empty()) return set;
  detail::Sampler s(seed);
  const detail::Sphere sphere = detail::bounding_sphere(mesh);
  set.rays.reserve(count);
  while (set.rays.size() < count) {
    const std::uint32_t v = shared[s.index(shared.size())];
    const Vec3d n = normalize(normal[v] + Vec3d{1e-9, 2e-9, 3e-9});
    if (detail::append_aimed_ray(s, sphere, mesh.positions[v], n, set))
      set.target_vertex.push_back(v);
  }
  return set;
}

}  // namespace sketch::rays
