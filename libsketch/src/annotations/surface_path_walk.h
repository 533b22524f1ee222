// SPDX-License-Identifier: BSD-3-Clause
// The walk behind walk_between and trace_piece: following a cut plane across a mesh from one
// bound point to another, within a bounded part of the plane (the sweep), across non-manifold
// edges too. Internal to libsketch.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "sketch/annotations/surface_path.h"

namespace sketch::path_walk {

/// The part of the cut plane a walk may use: the points on the inner side of `lines` lines
/// (each given by a point and a unit normal pointing inwards), or no farther than `reach` from
/// the segment a-b, within `slack` (world units) either way.
struct Sweep {
  int lines = 0;
  std::array<Vec3d, 2> origin{};
  std::array<Vec3d, 2> inward{};
  Vec3d a, b;
  double reach = 0;
  double slack = 0;
  /// What leaving the sweep means, for the error: completes "the path <where> ...".
  std::string leaving;

  bool contains(const Vec3d& p) const;

  /// The wedge between the camera's rays through a and b (perspective), or the strip between
  /// the lines through a and b along the view direction (parallel): what the pen swept.
  /// lines is 0 when a, b and the eye are on one line.
  static Sweep between_rays(const Vec3d& a, const Vec3d& b, const Camera& camera);
  /// The points no farther from the segment a-b than its length.
  static Sweep around_segment(const Vec3d& a, const Vec3d& b);
  /// This sweep with the points no farther than `reach` from the segment a-b.
  Sweep widened(double reach) const;
};

/// The triangles around each mesh edge that has no neighbour in the adjacency (a border edge,
/// or an edge shared by three or more triangles), found in one pass over the mesh the first
/// time they are asked for, then kept for the walks that follow.
class OpenEdges {
 public:
  struct Side {
    std::uint32_t triangle;
    int edge;
  };
  /// The other triangles holding edge `edge` of `triangle` (empty on a border edge): the
  /// adjacency's own record of the mesh's non-manifold edges.
  std::vector<Side> others(const TriangleMesh& mesh, const MeshAdjacency& adjacency,
                           std::uint32_t triangle, int edge);
};

/// The points from `from` to `to` along the cut plane, as walk_between() describes, staying
/// within the first sweep; when no way gets through, within the next one, and so on. `where`
/// names the two points in errors ("between samples 2 and 3"); the error says the worst any
/// way met (a border or hole first), in the first sweep's words.
std::vector<SurfaceHit> walk_cut(const Scene& scene, const SurfaceHit& from, const SurfaceHit& to,
                                 const Vec3d& cut_point, const Vec3d& cut_normal,
                                 std::span<const Sweep> sweeps, std::size_t max_triangles,
                                 const std::string& where, OpenEdges& open_edges);

/// The longest edge (world) of the triangle a mesh point is bound to; 0 when it names none.
double triangle_size(const Scene& scene, const SurfaceHit& hit);

/// Whether a point is bound to a triangle of one of the scene's meshes.
bool on_mesh(const Scene& scene, const SurfaceHit& hit);

}  // namespace sketch::path_walk
