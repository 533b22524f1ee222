// SPDX-License-Identifier: GPL-3.0-or-later
#include "geodesic/surface_distances.h"

#include "geodesic/windowed_path.h"

namespace sketch::geodesic {

auto SurfaceDistances::key_of(const SurfaceHit& from, const SurfaceHit& to) const
    -> std::optional<Key> {
  const int surface = from.surface;
  if (surface < 0 || surface != to.surface || surface >= scene_->surface_count() ||
      scene_->kind(surface) != SurfaceKind::mesh || from.triangle < 0 || to.triangle < 0)
    return std::nullopt;
  // The distance is symmetric: one key for both directions.
  const Key key{surface, from.triangle, from.b1, from.b2, to.triangle, to.b1, to.b2};
  const Key reversed{surface, to.triangle, to.b1, to.b2, from.triangle, from.b1, from.b2};
  return std::min(key, reversed);
}

std::optional<std::optional<double>> SurfaceDistances::known(const SurfaceHit& from,
                                                             const SurfaceHit& to) const {
  const std::optional<Key> key = key_of(from, to);
  if (!key) return std::optional<double>{};
  const std::lock_guard lock(known_mutex_);
  if (const auto it = known_.find(*key); it != known_.end()) return it->second;
  return std::nullopt;
}

std::optional<double> SurfaceDistances::operator()(const SurfaceHit& from, const SurfaceHit& to) {
  const std::optional<Key> key = key_of(from, to);
  if (!key) return std::nullopt;
  if (const auto answer = known(from, to)) return *answer;
  const int surface = from.surface;
  std::unique_ptr<EdgeGraph>& graph = graphs_[surface];
  if (!graph) graph = std::make_unique<EdgeGraph>(scene_->mesh(surface));
  std::optional<double> result;
  try {
    const MeshPoint stops[] = {mesh_point_of(from), mesh_point_of(to)};
    ++solved_;
    result = windowed_shortest_path(*graph, scene_->adjacency(surface), stops,
                                    {scene_->placement(surface), surface})
                 .length;
  } catch (const std::exception&) {
    // Points on different parts, on faces the solver leaves out, or a solve that failed
    // otherwise: no surface length (the row's note says there is no path).
  }
  const std::lock_guard lock(known_mutex_);
  known_.emplace(*key, result);
  return result;
}

}  // namespace sketch::geodesic
