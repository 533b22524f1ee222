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
/// triangle its end point is bound to. The triangle entered is the one across that edge: its
/// neighbour, or at an edge shared by three or more triangles (non-manifold) one of the others
/// on that edge. Where the cut passes exactly through a mesh vertex, the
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

/// Why a path could not be made: it ran off the mesh (a hole or the border), left the part of
/// the surface it may use (see walk_between), or lies between two surfaces. The message says
/// where, in the user's words.
struct PathError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// The points from `from` to `to` (both on the same mesh of the scene), walking across the
/// triangles where the mesh meets the cut plane (world point and normal; the plane holds both
/// points), the straight cut used to join imported points. Returns from, the edge crossings in
/// order, then to; when the walk reaches `to` in a triangle other than its own (`to` lies on
/// an edge or a vertex of that one too, or inside it when it is a copy of `to`'s triangle with
/// the same three vertices, a scan's doubled face), `to` bound to that triangle comes first;
/// `from` is held by copies of its triangle too. A point
/// within 1e-9 (barycentric) of an edge or vertex lies on it, and the walk may leave `from`
/// from any triangle around it. The walk stays in the segment's neighbourhood: no crossing is
/// farther from the straight segment from-to than the two points are apart, so it never goes
/// the long way round a closed section; only when no way gets through so (a fold of a scan's
/// surface) does it try again as far out as twice the size of the triangles holding the two
/// points. Within that, it follows the cut every way from `from`
/// (both ways, and into every other triangle at an edge shared by three or more triangles),
/// always extending the way walked least far, and returns the first to reach `to`: the
/// shortest along the cut (max_triangles bounds each way). Same triangle: {from, to}. Uses
/// scene.adjacency(); the first walk through a non-manifold edge also makes one pass over the
/// mesh to find the triangles around such edges. Throws PathError when a point is not on a
/// mesh, the points are on different meshes, the plane is degenerate or misses `from`, or no
/// way reaches `to`: every way ran into a border or a hole (the message says "leaves the
/// mesh"), left the neighbourhood, went round, or took more than `max_triangles` steps.
std::vector<SurfaceHit> walk_between(const Scene& scene, const SurfaceHit& from,
                                     const SurfaceHit& to, const Vec3d& cut_point,
                                     const Vec3d& cut_normal, std::size_t max_triangles = 100000);

/// The walk from a to b (on one mesh) in the plane through both that holds their mean normal:
/// how two points of a curve moved onto the surface one by one (transfer, editing) are joined.
/// {a, b} when they are the same point; nothing when the plane is undefined (the normals lie
/// along a to b) or the walk fails.
std::optional<std::vector<SurfaceHit>> walk_along_normals(const Scene& scene, const SurfaceHit& a,
                                                          const SurfaceHit& b);

/// The walk that joins two consecutive hits of a drawn stroke: along the plane through both
/// and the camera's eye, within the wedge between the rays through them (what the pen swept
/// between the two samples; for a parallel camera, the plane through both along the view
/// direction, within the strip between the lines through them). A walk that would leave the
/// wedge (to go round behind the surface, or past a hole between the samples) fails instead.
/// Only when no way gets through within the wedge (a fold of a scan's surface that pokes out
/// of it near a hit) does it try again in the wedge together with the neighbourhood of the
/// segment between the hits: the points no farther from it than the hits are apart, or than
/// twice the size of the triangles they are on.
/// Where the plane through the eye is degenerate (both hits on one ray), the plane through
/// both holding their mean normal, within the segment's neighbourhood, as walk_between. Walks
/// as walk_between() does otherwise, and throws PathError as it does.
std::vector<SurfaceHit> walk_swept(const Scene& scene, const SurfaceHit& from, const SurfaceHit& to,
                                   const Camera& camera, std::size_t max_triangles = 100000);

/// A drawn stroke piece's bound polyline: its hits joined by walk_swept(), the section of the
/// surface swept by consecutive sample rays. Hits on planes or the view plane, and
/// consecutive hits on different surfaces, are joined straight. Throws PathError as
/// walk_swept() does, naming the samples.
SurfacePath trace_piece(const Scene& scene, const ProjectedStroke& projection,
                        const StrokePiece& piece, const Camera& camera);

/// Closes a path: walks from its last point back to its first (the cut plane holds both points
/// and their mean normal; the walk stays in the segment's neighbourhood, as walk_between's)
/// and sets `closed`. Throws PathError as walk_between() does.
void close_path(const Scene& scene, SurfacePath& path);

}  // namespace sketch
