// SPDX-License-Identifier: BSD-3-Clause
// The mesh's edges as a weighted graph over its vertices, and the shortest path along them
// (Dijkstra): the quick, too-long answer a geodesic is measured against, shown as a preview
// while the exact path is solved, and the bound that sizes the exact solver's window.
#pragma once

#include <cstdint>
#include <limits>
#include <optional>
#include <span>
#include <vector>

#include "sketch/cancel.h"
#include "sketch/geodesics/mesh_point.h"
#include "sketch/mesh/mesh.h"

namespace sketch {

/// Every usable triangle's three edges, both ways, grouped by vertex (compressed rows). Built
/// once per mesh in O(triangles + vertices); `mesh` must outlive it. Degenerate and
/// non-finite triangles (triangle_usable() false) add no edges.
class EdgeGraph {
 public:
  struct Edge {
    std::uint32_t vertex;    ///< the other end
    std::uint32_t triangle;  ///< a triangle that has this edge
  };

  explicit EdgeGraph(const TriangleMesh& mesh, const CancelToken* cancel = nullptr);

  const TriangleMesh& mesh() const { return *mesh_; }
  std::span<const Edge> edges_of(std::uint32_t vertex) const {
    return {edges_.data() + first_[vertex], edges_.data() + first_[vertex + 1]};
  }

 private:
  const TriangleMesh* mesh_;
  std::vector<std::uint32_t> first_;  ///< vertex v's edges are edges_[first_[v], first_[v+1])
  std::vector<Edge> edges_;
};

/// A path along the surface as bound points, with its length in the mesh's own frame.
struct MeshPath {
  /// from, the vertices passed, to. Each point after the first is bound to a triangle holding
  /// the segment that ends at it (as SurfacePath binds its points), so the polyline never
  /// leaves the surface; a vertex is a corner of that triangle (two barycentrics 0).
  std::vector<MeshPoint> points;
  double length = 0;  ///< in the mesh's own frame
};

/// The shortest path from `from` to `to` that goes straight from `from` to a corner of its
/// triangle, along mesh edges, then straight from a corner of `to`'s triangle to `to`; or the
/// straight segment when both are on one triangle. A* with the straight distance to `to` as
/// its estimate, so it searches an ellipse-like region around the two points, not the whole
/// mesh. Never shorter than the exact geodesic, usually a few percent longer. Nothing when
/// no such path is at most `max_length` long (other connected parts, or too far). Both
/// triangles must be usable.
std::optional<MeshPath> edge_graph_path(
    const EdgeGraph& graph, const MeshPoint& from, const MeshPoint& to,
    double max_length = std::numeric_limits<double>::infinity());

}  // namespace sketch
