// SPDX-License-Identifier: GPL-3.0-or-later
#include "geodesic/surface_distances.h"

#include "geodesic/windowed_path.h"

namespace sketch::geodesic {

std::optional<double> SurfaceDistances::operator()(const SurfaceHit& from, const SurfaceHit& to) {
  const int surface = from.surface;
  if (surface < 0 || surface != to.surface || surface >= scene_->surface_count() ||
      scene_->kind(surface) != SurfaceKind::mesh || from.triangle < 0 || to.triangle < 0)
    return std::nullopt;
  // The distance is symmetric: one key for both directions.
  Key key{surface, from.triangle, from.b1, from.b2, to.triangle, to.b1, to.b2};
  const Key reversed{surface, to.triangle, to.b1, to.b2, from.triangle, from.b1, from.b2};
  if (reversed < key) key = reversed;
  if (const auto it = known_.find(key); it != known_.end()) return it->second;
  std::unique_ptr<EdgeGraph>& graph = graphs_[surface];
  if (!graph) graph = std::make_unique<EdgeGraph>(scene_->mesh(surface));
  std::optional<double> result;
  try {
    const MeshPoint stops[] = {mesh_point_of(from), mesh_point_of(to)};
    ++solved_;
    result = windowed_shortest_path(*graph, scene_->adjacency(surface), stops,
                                    {scene_->placement(surface), surface})
                 .length;
  } catch (const GeodesicError&) {
    // Points on different parts, or on faces the solver leaves out: no surface length.
  }
  known_.emplace(key, result);
  return result;
}

}  // namespace sketch::geodesic
