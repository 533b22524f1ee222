// SPDX-License-Identifier: BSD-3-Clause
// Points on one mesh made into a bound path: consecutive points that share no triangle are
// joined over the surface (the edge path between them, optionally pulled straight), so the
// polyline never cuts through the air. Straighten and Project onto surface start from it.
#pragma once

#include <span>

#include "sketch/geodesics/edge_graph.h"
#include "sketch/strokes/scene.h"

namespace sketch {

/// `points` (at least one, all bound to mesh `surface` of `scene`, usable triangles) as a
/// MeshPath in the mesh's own frame. A point lying on the triangle of the point after it (to
/// 1e-9 of the mesh's size) is followed directly; otherwise the two are joined by their edge
/// path (edge_graph_path; the mesh's EdgeGraph is built at the first such gap, so a path that
/// is walked already costs none), pulled straight on its own (shorten_path) when `pull_joins`.
/// Throws PathError when no path joins two of them.
MeshPath join_over_surface(const Scene& scene, int surface, std::span<const SurfaceHit> points,
                           bool pull_joins);

}  // namespace sketch
