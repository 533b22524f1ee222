// SPDX-License-Identifier: BSD-3-Clause
// Project onto surface: a curve drawn on a plane, or imported, moved onto the scan by
// snap-to-surface, point by point, and joined over the mesh, with how far each point moved.
#pragma once

#include <limits>
#include <vector>

#include "sketch/annotations/surface_path.h"
#include "sketch/strokes/scene.h"

namespace sketch {

struct ProjectedPath {
  SurfacePath path;               ///< on one mesh, bound
  int surface = -1;               ///< the mesh it is on
  std::vector<double> residuals;  ///< how far each of the curve's points moved, in order
  double median_residual = 0;
  double max_residual = 0;
};

/// Each point of `path` (on a plane, on another mesh, anywhere) moved to the nearest point of
/// the scene's meshes (Scene::snap), all onto the mesh the first point snaps to, then joined
/// over that mesh: where two consecutive points share no triangle, by the edge path between
/// them pulled straight on its own (join_over_surface), so the curve keeps its shape at its
/// points. A closed path stays closed (its last point is joined back to its first). Throws
/// PathError naming the first point that has no mesh within `max_distance` (world units) or
/// is nearest to another mesh than the first point, and when no path joins two points.
ProjectedPath project_onto_surface(const Scene& scene, const SurfacePath& path,
                                   double max_distance = std::numeric_limits<double>::infinity());

}  // namespace sketch
