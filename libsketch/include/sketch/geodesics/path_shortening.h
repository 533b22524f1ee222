// SPDX-License-Identifier: BSD-3-Clause
// Shortening a path on a mesh without changing where it goes: the shortest path through the
// triangles it passes (the strip unfolded into the plane, string pulled through it), then
// re-routed round the vertices it still bends at wherever the other side is the short way.
// A shortened edge-graph path is a tight upper bound on the geodesic (it sizes the exact
// solver's window), and a shortened drawn stroke is the stroke pulled straight.
#pragma once

#include "sketch/geodesics/edge_graph.h"
#include "sketch/mesh/mesh.h"
#include "sketch/mesh/mesh_adjacency.h"

namespace sketch {

/// Shortens `path` without moving its ends. The triangles the path passes form a strip
/// (where it passes a mesh vertex, the fan of triangles round that vertex on the side where
/// the angle between the incoming and the outgoing segment is smaller; on a border vertex the
/// side that exists); the strip is unfolded into the plane one shared edge at a time and the
/// shortest path through it found (the "funnel" algorithm). Then, for up to `max_rounds`
/// rounds: where that path bends round a mesh vertex whose angle on the other side is below
/// pi, the strip is re-routed round the other side and the funnel run again (a simple form of
/// Sharp and Crane's FlipOut), until no bend can be undone. Borders and non-manifold edges
/// (no neighbour in `adjacency`) are walls: the strip never crosses them. Where the path
/// steps between two triangles that are not joined through the point between them (a
/// non-manifold edge it crossed, a doubled face), that point stays fixed and the pieces on
/// either side are shortened apart.
///
/// Accepts what edge_graph_path returns (points at mesh vertices) and polylines whose interior
/// points are edge crossings (a drawn stroke's bound points); points bound as MeshPath
/// describes, repeated points allowed. The result is bound the same way: the first and last
/// points are `path`'s own, every point after the first is bound to a triangle holding the
/// segment that ends at it, crossings lie on edges (one barycentric 0) and the points where
/// the path touches a vertex on that vertex. Its length is that of its polyline in the
/// mesh's own frame, never more than `path`'s; when nothing shorter is found (or the input
/// cannot be followed) `path` itself comes back, its length recomputed the same way.
/// `adjacency` must be built from `mesh`. Each round moves the path past one layer of
/// vertices at each bend, so a path far from straight needs as many rounds as there are
/// vertices between it and the shortest one (an edge-graph path on a 20 x 20 grid: up to 16);
/// each round costs time linear in the strip's length, and rounds stop as soon as none helps.
MeshPath shorten_path(const TriangleMesh& mesh, const MeshAdjacency& adjacency,
                      const MeshPath& path, int max_rounds = 64);

/// The length of a bound polyline in the mesh's own frame.
double polyline_length(const TriangleMesh& mesh, const MeshPath& path);

}  // namespace sketch
