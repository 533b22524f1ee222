// SPDX-License-Identifier: BSD-3-Clause
// Nearest points on triangles and meshes: the one snap-to-surface query of libsketch.
#pragma once

#include <cstdint>

#include "sketch/geometry/vec.h"

namespace sketch {

/// The nearest point of a mesh (or triangle) to a query point, in the mesh's own frame.
struct ClosestPoint {
  std::uint32_t triangle = 0;  ///< triangle id in mesh order
  double b1 = 0, b2 = 0;       ///< point = (1-b1-b2) v0 + b1 v1 + b2 v2
  double distance2 = 0;        ///< squared distance from the query
  Vec3d point;
};

/// Nearest point to `p` on the triangle (a, b, c), found by the Voronoi regions of its
/// vertices, edges and face (Ericson, Real-Time Collision Detection, 5.1.5), in double.
/// `triangle` is left 0.
ClosestPoint closest_on_triangle(const Vec3d& p, const Vec3d& a, const Vec3d& b, const Vec3d& c);

}  // namespace sketch
