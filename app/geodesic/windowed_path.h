// SPDX-License-Identifier: GPL-3.0-or-later
// Exact shortest paths on big scans: each leg is solved on the triangles of an ellipsoid
// around its two ends, sized by the leg's edge-graph path, instead of on the whole mesh.
#pragma once

#include <cstddef>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "geodesic/geodesic_path.h"
#include "sketch/geodesics/edge_graph.h"
#include "sketch/mesh/mesh_adjacency.h"

namespace sketch::geodesic {

/// How one leg was solved.
struct LegReport {
  double edge_length = 0;       ///< the edge-graph path's length (mesh frame)
  double shortened_length = 0;  ///< that path pulled straight (shorten_path): the first bound L
  double bound = 0;             ///< L of the window the exact path came from
  double length = 0;            ///< the exact leg's length (mesh frame), at most `bound`
  std::size_t window_triangles = 0;
  int windows = 0;  ///< windows tried (more than one only where faces left out cut the first)
  GeodesicMeshReport left_out;  ///< what the last window's CGAL mesh left out
  double edge_ms = 0;           ///< the edge-graph path and its shortening
  double window_ms = 0;         ///< choosing the windows' triangles and building their CGAL meshes
  double exact_ms = 0;          ///< the exact solves
};

/// The exact shortest path through `stops` (at least two) over graph.mesh(). Each leg from a
/// to b starts from its edge-graph path pulled straight (shorten_path with `adjacency`, built
/// from the same mesh), L long; every path from a to b no longer than L
/// lies in the ellipsoid |x - a| + |x - b| <= L, so the exact path over the triangles meeting
/// it is the shortest over the whole mesh. Where faces CGAL cannot hold cut that window
/// apart, L doubles until the window is the whole mesh. The points name the whole mesh's
/// triangles, as shortest_path() does, and the result equals it up to rounding. Throws
/// GeodesicError as shortest_path() does. `legs` (optional) receives one report per leg.
GeodesicPath windowed_shortest_path(const EdgeGraph& graph, const MeshAdjacency& adjacency,
                                    std::span<const MeshPoint> stops, const PathFrame& frame = {},
                                    std::vector<LegReport>* legs = nullptr);

/// The exact path through `stops` while stop `moving` is dragged: each fixed neighbour of it
/// keeps a SourceTree on a window around it and the moving point, so each new position is a
/// walk back through the trees (milliseconds), not a new solve. A tree's window (foci: the
/// neighbour a and the point b0 it was built for, bound L) holds every path from a to x no
/// longer than L - |x - b0|; the path found for x is the shortest when its length d meets
/// d + |x - b0| <= L, and the tree is built again around x when it does not (or when x leaves
/// the window). Legs between fixed stops are solved once. `graph` and `adjacency` must
/// outlive it.
class MovingStop {
 public:
  MovingStop(const EdgeGraph& graph, const MeshAdjacency& adjacency, std::vector<MeshPoint> stops,
             std::size_t moving);
  ~MovingStop();
  MovingStop(const MovingStop&) = delete;
  MovingStop& operator=(const MovingStop&) = delete;

  /// The path with the moving stop at `where`, world points through `frame`, the trees built
  /// or built again as needed. Throws GeodesicError as windowed_shortest_path() does.
  GeodesicPath path_with(const MeshPoint& where, const PathFrame& frame = {});
  /// The same from the trees as they are, building none (milliseconds): nothing when a tree
  /// is missing, or does not hold the path for `where`.
  std::optional<GeodesicPath> path_from_trees(const MeshPoint& where, const PathFrame& frame = {});
  /// Builds the trees around the moving stop at `where` (the slow part; any one thread).
  void prepare(const MeshPoint& where);
  int trees_built() const { return trees_built_; }

 private:
  struct Tree;
  /// Leg between the moving stop at `where` and `neighbour`; nothing when the tree cannot give
  /// it and `may_build` is false.
  std::optional<std::vector<MeshPoint>> leg_to(std::size_t neighbour, const MeshPoint& where,
                                               bool may_build);
  std::optional<GeodesicPath> assemble(const MeshPoint& where, const PathFrame& frame,
                                       bool may_build);
  void build(std::size_t neighbour, const MeshPoint& where);

  const EdgeGraph& graph_;
  const MeshAdjacency& adjacency_;
  std::vector<MeshPoint> stops_;
  std::size_t moving_;
  std::vector<std::vector<MeshPoint>> fixed_legs_;  ///< leg i (stop i to i + 1), when fixed
  std::vector<std::unique_ptr<Tree>> trees_;        ///< by neighbour stop, when adjacent
  int trees_built_ = 0;
};

}  // namespace sketch::geodesic
