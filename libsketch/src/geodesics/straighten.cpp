// SPDX-License-Identifier: BSD-3-Clause
#include "sketch/geodesics/straighten.h"

#include "sketch/geodesics/path_shortening.h"
#include "sketch/geodesics/surface_join.h"

namespace sketch {

SurfacePath straighten(const Scene& scene, const SurfacePath& path) {
  if (path.closed) throw PathError("a closed curve has no ends to pull it taut between");
  if (path.points.size() < 2) throw PathError("a curve needs two points to be straightened");
  const int surface = path.points.front().surface;
  if (surface < 0 || surface >= scene.surface_count() || scene.kind(surface) != SurfaceKind::mesh)
    throw PathError("the curve is not on a mesh");
  const TriangleMesh& mesh = scene.mesh(surface);
  for (const SurfaceHit& h : path.points)
    if (h.surface != surface || h.triangle < 0 ||
        static_cast<std::size_t>(h.triangle) >= mesh.triangle_count() ||
        !triangle_usable(mesh, static_cast<std::size_t>(h.triangle)))
      throw PathError("the curve leaves its mesh (it runs over another surface too)");
  // Sampled points are joined over the surface first; the pulling takes out the zig-zags.
  const MeshPath along = join_over_surface(scene, surface, path.points, false);
  const MeshPath taut = shorten_path(mesh, scene.adjacency(surface), along);
  SurfacePath out;
  out.points.reserve(taut.points.size());
  for (const MeshPoint& p : taut.points)
    out.points.push_back(world_hit(mesh, p, scene.placement(surface), surface));
  return out;
}

}  // namespace sketch
