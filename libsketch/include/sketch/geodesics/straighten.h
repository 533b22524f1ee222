// SPDX-License-Identifier: BSD-3-Clause
// Straighten: a curve on a mesh pulled taut over the surface, as a string would be, without
// lifting it over a bump or passing a hole on the other side: the locally shortest path that
// goes the way the curve went (not the global shortest path, which may go round elsewhere).
#pragma once

#include "sketch/annotations/surface_path.h"
#include "sketch/strokes/scene.h"

namespace sketch {

/// The open bound path `path` (all its points on one mesh of `scene`) pulled taut between its
/// two ends through the triangles it passes (shorten_path, with the mesh's adjacency); where
/// two consecutive points share no triangle (a curve sampled, not walked), the edge path
/// between them (edge_graph_path) joins them first. Never longer, same ends, bound the same way
/// (every point on its triangle, consecutive points sharing one), world points through the mesh's
/// placement. Throws PathError, saying why, for a closed path, one with fewer than two points, or
/// one not wholly on one mesh.
SurfacePath straighten(const Scene& scene, const SurfacePath& path);

}  // namespace sketch
