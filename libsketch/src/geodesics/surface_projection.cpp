// SPDX-License-Identifier: BSD-3-Clause
#include "sketch/geodesics/surface_projection.h"

#include <algorithm>
#include <string>

#include "sketch/geodesics/surface_join.h"

namespace sketch {

ProjectedPath project_onto_surface(const Scene& scene, const SurfacePath& path,
                                   double max_distance) {
  if (path.points.empty()) throw PathError("the curve has no points");
  ProjectedPath out;
  std::vector<SurfaceHit> snapped;
  SnapOptions options;
  options.max_distance = max_distance;
  for (std::size_t i = 0; i < path.points.size(); ++i) {
    const std::optional<SnappedPoint> s = scene.snap(path.points[i].point, options);
    if (!s)
      throw PathError("point " + std::to_string(i + 1) + " has no mesh within " +
                      std::to_string(max_distance));
    if (i == 0) {
      out.surface = s->hit.surface;
      options.filter.only = {out.surface};  // the rest go onto the same mesh
    }
    snapped.push_back(s->hit);
    out.residuals.push_back(s->residual);
  }
  if (path.closed) snapped.push_back(snapped.front());
  const TriangleMesh& mesh = scene.mesh(out.surface);
  const MeshPath joined = join_over_surface(scene, out.surface, snapped, true);
  for (const MeshPoint& p : joined.points)
    out.path.points.push_back(world_hit(mesh, p, scene.placement(out.surface), out.surface));
  if (path.closed) {
    out.path.points.pop_back();  // the first point again: closed says so
    out.path.closed = true;
  }
  std::vector<double> sorted = out.residuals;
  std::sort(sorted.begin(), sorted.end());
  out.median_residual = sorted[sorted.size() / 2];
  out.max_residual = sorted.back();
  return out;
}

}  // namespace sketch
