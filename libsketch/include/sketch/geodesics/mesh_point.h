// SPDX-License-Identifier: BSD-3-Clause
// A point on a triangle mesh as a path stores it: a triangle and barycentrics, in the mesh's
// own frame; and its world form, bound as every SurfaceHit is.
#pragma once

#include <cstdint>

#include "sketch/geometry/affine_transform.h"
#include "sketch/mesh/mesh.h"
#include "sketch/strokes/surface_hit.h"

namespace sketch {

/// (1-b1-b2) v0 + b1 v1 + b2 v2 of `triangle` (mesh order).
struct MeshPoint {
  std::int64_t triangle = -1;
  double b1 = 0;
  double b2 = 0;
  bool operator==(const MeshPoint&) const = default;
};

/// The point in the mesh's own frame (positions, without origin). The triangle must exist.
Vec3d local_position(const TriangleMesh& mesh, const MeshPoint& p);

/// The point as a SurfaceHit of scene surface `surface`: world position through `placement`
/// (Scene::placement) and the triangle's world unit normal in winding order ((0, 0, 0) for a
/// degenerate triangle). Scene's own hits (intersect, snap, reattach) are made by it too.
SurfaceHit world_hit(const TriangleMesh& mesh, const MeshPoint& p, const AffineTransform& placement,
                     int surface);

inline MeshPoint mesh_point_of(const SurfaceHit& h) {
  return {h.triangle, h.b1, h.b2};
}

}  // namespace sketch
