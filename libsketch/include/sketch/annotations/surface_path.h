// SPDX-License-Identifier: BSD-3-Clause
// Bound surface polylines: what a curve on a mesh truly is. Every point is bound to a mesh
// (triangle and barycentrics) and consecutive points lie on the same or adjacent triangles, so
// the polyline never leaves the surface. Lengths, regions and exports use it; the Bézier of a
// drawn stroke is its smooth form for display and editing.
#pragma once

#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "sketch/camera/camera.h"
#include "sketch/mesh/mesh_adjacency.h"
#include "sketch/strokes/projection.h"
#include "sketch/strokes/scene.h"
#include "sketch/strokes/surface_hit.h"

namespace sketch {

/// A polyline on the scene's surfaces. On a mesh, consecutive points share a triangle: a point
/// where the polyline crosses an edge lies on that edge (one barycentric 0) and is recorded
/// once, bound to the triangle the path leaves, so every segment of nonzero length lies in the
/// triangle its end point is bound to. Where the cut passes exactly through a mesh vertex, the
/// crossings there lie on the vertex (two barycentrics 0), recorded once for each triangle
/// around it that the walk steps through (segments of zero length). Points on planes are
/// joined straight (a straight segment never leaves its plane). `t` of each point is unused.
struct SurfacePath {
  std::vector<SurfaceHit> points;
  bool closed = false;  ///< the last point joins the first (the join is walked too)

  /// World length of the polyline, with the closing segment when closed.
  double length() const;
  bool operator==(const SurfacePath&) const = default;
};

/// Why a path could not be made: it ran off the mesh (a hole or the border), through a
/// non-manifold edge, or between two surfaces. The message says where, in the user's words.
struct PathError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// The points from `from` to `to` (both on the same mesh of the scene), walking across the
/// triangles where the mesh meets the cut plane (world point and normal; the plane holds both
/// points): the section of the surface swept by the rays between two pen samples, or the
/// straight cut used to join imported points. Returns from, the edge crossings in order, then
/// to; when the walk reaches `to` in a triangle other than its own (`to` lies on an edge or a
/// vertex of that one too), `to` bound to that triangle comes first. A point within 1e-9
/// (barycentric) of an edge or vertex lies on it, and the walk may leave `from` from any
/// triangle around it. The walk follows the cut both ways from `from`, always extending the one
/// walked less far, and returns the first to reach `to`: the short way round (max_triangles
/// bounds each way). Same triangle: {from, to}. Uses
/// scene.adjacency(). Throws PathError when a point is not on a mesh, the points are on
/// different meshes, the plane is degenerate or misses `from`, the walk leaves the mesh (a
/// border, a hole, a non-manifold edge), or it does not reach `to` within `max_triangles`
/// steps.
std::vector<SurfaceHit> walk_between(const Scene& scene, const SurfaceHit& from,
                                     const SurfaceHit& to, const Vec3d& cut_point,
                                     const Vec3d& cut_normal, std::size_t max_triangles = 100000);

/// A drawn stroke piece's bound polyline: its hits joined by walking the section of the
/// surface swept by consecutive sample rays (the plane through both hits and the camera's eye,
/// or along the view direction for a parallel camera). Hits on planes or the view plane, and
/// consecutive hits on different surfaces, are joined straight. Throws PathError as
/// walk_between() does.
SurfacePath trace_piece(const Scene& scene, const ProjectedStroke& projection,
                        const StrokePiece& piece, const Camera& camera);

/// Closes a path: walks from its last point back to its first (the cut plane holds both points
/// and their mean normal) and sets `closed`. Throws PathError as walk_between() does.
void close_path(const Scene& scene, SurfacePath& path);

}  // namespace sketch
