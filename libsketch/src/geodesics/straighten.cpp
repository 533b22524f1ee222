// SPDX-License-Identifier: BSD-3-Clause
#include "sketch/geodesics/straighten.h"

#include <optional>
#include <string>

#include "sketch/bvh/closest_point.h"
#include "sketch/geodesics/edge_graph.h"
#include "sketch/geodesics/path_shortening.h"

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
  // Where two consecutive points share no triangle (samples joined straight, through the air),
  // the edge path between them joins them over the surface first; the pulling then takes out
  // its zig-zags.
  std::optional<EdgeGraph> graph;
  const double tolerance = 1e-9 * (1 + length(Vec3d(mesh.bounds().upper - mesh.bounds().lower)));
  MeshPath along;
  along.points.push_back(mesh_point_of(path.points.front()));
  for (std::size_t i = 1; i < path.points.size(); ++i) {
    const MeshPoint from = along.points.back(), to = mesh_point_of(path.points[i]);
    const auto& t = mesh.triangles[static_cast<std::size_t>(to.triangle)];
    const ClosestPoint c =
        closest_on_triangle(local_position(mesh, from), Vec3d(mesh.positions[t[0]]),
                            Vec3d(mesh.positions[t[1]]), Vec3d(mesh.positions[t[2]]));
    if (c.distance2 > tolerance * tolerance) {
      if (!graph) graph.emplace(mesh);
      const auto joined = edge_graph_path(*graph, from, to);
      if (!joined)
        throw PathError("points " + std::to_string(i) + " and " + std::to_string(i + 1) +
                        " are on parts of the mesh no path joins");
      along.points.insert(along.points.end(), joined->points.begin() + 1, joined->points.end() - 1);
    }
    along.points.push_back(to);
  }
  along.length = polyline_length(mesh, along);
  const MeshPath taut = shorten_path(mesh, scene.adjacency(surface), along);
  SurfacePath out;
  out.points.reserve(taut.points.size());
  for (const MeshPoint& p : taut.points)
    out.points.push_back(world_hit(mesh, p, scene.placement(surface), surface));
  return out;
}

}  // namespace sketch
