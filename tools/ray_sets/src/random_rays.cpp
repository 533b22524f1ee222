// SPDX-License-Identifier: GPL-3.0-or-later
// Random and mixed rays.
#include "ray_sets/ray_set.h"
#include "sampling.h"

namespace sketch::rays {
namespace {

/// Up to `n` rays of a 64x64 grid over the viewport of a random camera.
void append_grid(const detail::Sphere& sphere, detail::Sampler& s, std::size_t n,
                 std::vector<Ray>& rays) {
  const Camera cam = detail::random_camera(sphere, s);
  const int side = 64;
  for (int j = 0; j < side && n > 0; ++j)
    for (int i = 0; i < side && n > 0; ++i, --n)
      rays.push_back(
          cam.ray((i + 0.5) * cam.viewport_width / side, (j + 0.5) * cam.viewport_height / side)
              .to_float());
}

/// `grid_rays` rays of camera grids, then random rays up to `count`.
RaySet grids_then_random(RayKind kind, const TriangleMesh& mesh, std::size_t count,
                         std::size_t grid_rays, std::uint64_t seed) {
  RaySet set;
  set.kind = kind;
  if (mesh.triangle_count() == 0) return set;
  detail::Sampler s(seed);
  const detail::Sphere sphere = detail::bounding_sphere(mesh);
  const BBox box = mesh.bounds();
  set.rays.reserve(count);
  while (set.rays.size() < grid_rays)
    append_grid(sphere, s, grid_rays - set.rays.size(), set.rays);
  while (set.rays.size() < count)
    set.rays.push_back(detail::random_ray(sphere, box, s));
  return set;
}

}  // namespace

RaySet random_rays(const TriangleMesh& mesh, std::size_t count, std::uint64_t seed) {
  return grids_then_random(RayKind::random, mesh, count, 0, seed);
}

RaySet mixed_rays(const TriangleMesh& mesh, std::size_t count, std::uint64_t seed) {
  return grids_then_random(RayKind::mixed, mesh, count, count / 2, seed);
}

}  // namespace sketch::rays
