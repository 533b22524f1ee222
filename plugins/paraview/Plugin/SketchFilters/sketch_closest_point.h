// Nearest point of a triangle mesh to a query point, through the BVH of a sketch::MeshBvh.
// libsketch has closest-hit and any-hit ray queries only; this closest-point traversal over
// sketch::Bvh's public node layout (bvh.h) belongs in the core next to them (MeshBvh).
#pragma once

#include <cstdint>
#include <optional>

#include "sketch/mesh_bvh.h"
#include "sketch/vec.h"

namespace sketchpv {

struct NearestPoint {
  std::uint32_t triangle = 0;  ///< triangle id in the mesh
  double b1 = 0, b2 = 0;       ///< point = (1-b1-b2) v0 + b1 v1 + b2 v2
  double distance2 = 0;        ///< squared distance from the query
  sketch::Vec3d point;
};

/// Closest point to `p` on triangle (a, b, c), by the Voronoi regions of its vertices, edges
/// and face.
NearestPoint closest_on_triangle(const sketch::Vec3d& p, const sketch::Vec3d& a,
                                 const sketch::Vec3d& b, const sketch::Vec3d& c);

/// Nearest point of the BVH's usable triangles to `p`: nearest box first, boxes farther than the
/// best point so far skipped. Of equally near triangles the lowest id wins, so the answer does
/// not depend on the tree. nullopt for a mesh without usable triangles. Double precision.
std::optional<NearestPoint> nearest_point(const sketch::MeshBvh& bvh, const sketch::Vec3d& p);

/// The same answer by testing every usable triangle (the reference in tests).
std::optional<NearestPoint> nearest_point_brute_force(const sketch::TriangleMesh& mesh,
                                                      const sketch::Vec3d& p);

}  // namespace sketchpv
