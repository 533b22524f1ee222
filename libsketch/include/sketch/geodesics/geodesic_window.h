// SPDX-License-Identifier: BSD-3-Clause
// The part of a big scan a shortest path can use. A path from a to b no longer than L stays
// inside the ellipsoid {x : |x - a| + |x - b| <= L}, so the exact solver needs only the
// triangles that meet it: a few thousand of a million, for points a tenth of the scan apart.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "sketch/mesh/mesh.h"

namespace sketch {

/// The usable triangles T (mesh order) with dist(a, T) + dist(b, T) <= L, in the mesh's own
/// frame: every triangle that meets the ellipsoid, and a few near it (the test is a lower
/// bound of |x - a| + |x - b| over T). Any point of a triangle left out has
/// |x - a| + |x - b| > L, so no path from a to b through it is L long or shorter.
std::vector<std::uint32_t> ellipsoid_window(const TriangleMesh& mesh, const Vec3d& a,
                                            const Vec3d& b, double L);

/// A bound L at least this large makes ellipsoid_window() hold every usable triangle: the
/// largest |x - a| + |x - b| over the corners of the mesh's box (its own frame).
double whole_mesh_bound(const TriangleMesh& mesh, const Vec3d& a, const Vec3d& b);

/// Some of a mesh's triangles as a mesh of their own: the vertices they use (same origin and
/// float positions), the triangles in the order given, corners in the same order, so a
/// point's barycentrics are the same in both.
struct SubMesh {
  TriangleMesh mesh;
  std::vector<std::uint32_t> triangle_of;  ///< sub-mesh triangle -> the whole mesh's
  /// The whole mesh's triangle -> sub-mesh triangle, or -1 when it is not in the sub-mesh.
  std::int64_t local_triangle(std::int64_t whole) const;

 private:
  friend SubMesh sub_mesh(const TriangleMesh&, std::span<const std::uint32_t>);
  std::vector<std::int64_t> local_of_;  ///< indexed by the whole mesh's triangle
};

SubMesh sub_mesh(const TriangleMesh& mesh, std::span<const std::uint32_t> triangles);

}  // namespace sketch
