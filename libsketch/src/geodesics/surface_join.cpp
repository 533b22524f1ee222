// SPDX-License-Identifier: BSD-3-Clause
#include "sketch/geodesics/surface_join.h"

#include <optional>
#include <string>

#include "sketch/annotations/surface_path.h"
#include "sketch/bvh/closest_point.h"
#include "sketch/geodesics/path_shortening.h"

namespace sketch {

MeshPath join_over_surface(const Scene& scene, int surface, std::span<const SurfaceHit> points,
                           bool pull_joins) {
  const TriangleMesh& mesh = scene.mesh(surface);
  std::optional<EdgeGraph> graph;
  const BBox box = mesh.bounds();
  const double tolerance = 1e-9 * (1 + length(Vec3d(box.upper) - Vec3d(box.lower)));
  MeshPath along;
  along.points.push_back(mesh_point_of(points.front()));
  for (std::size_t i = 1; i < points.size(); ++i) {
    const MeshPoint from = along.points.back(), to = mesh_point_of(points[i]);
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
      const MeshPath join =
          pull_joins ? shorten_path(mesh, scene.adjacency(surface), *joined) : *joined;
      along.points.insert(along.points.end(), join.points.begin() + 1, join.points.end() - 1);
    }
    along.points.push_back(to);
  }
  along.length = polyline_length(mesh, along);
  return along;
}

}  // namespace sketch
