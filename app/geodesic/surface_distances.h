// SPDX-License-Identifier: GPL-3.0-or-later
// Exact distances along a scene's meshes for the measurements table: the windowed geodesic
// between two points, with each mesh's graphs built once and each answer kept.
#pragma once

#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <tuple>

#include "sketch/annotations/measurements.h"
#include "sketch/geodesics/edge_graph.h"
#include "sketch/strokes/scene.h"

namespace sketch::geodesic {

/// The shortest distance along the surface between two points on one mesh of `scene`
/// (windowed_shortest_path, world length through the mesh's placement), for measure_document.
/// Keeps each mesh's EdgeGraph and every distance asked for, so measuring a document again
/// after an edit only solves the new pairs. `scene` must outlive it. One thread at a time may
/// solve (operator()); known() may be called from any thread meanwhile.
class SurfaceDistances {
 public:
  explicit SurfaceDistances(const Scene& scene) : scene_(&scene) {}

  /// Nothing when the points are not on one mesh, or no path joins them.
  std::optional<double> operator()(const SurfaceHit& from, const SurfaceHit& to);
  /// The answer operator() gave for this pair (either way round), without solving: nothing
  /// when it was never asked. Points not on one mesh are known at once: no distance.
  std::optional<std::optional<double>> known(const SurfaceHit& from, const SurfaceHit& to) const;
  /// This object as measure_document's argument (it must outlive the function).
  SurfaceDistance function() {
    return [this](const SurfaceHit& a, const SurfaceHit& b) { return (*this)(a, b); };
  }
  std::size_t solved() const { return solved_; }  ///< exact solves run (answers not kept)

 private:
  using Key = std::tuple<int, std::int64_t, double, double, std::int64_t, double, double>;
  /// The pair's key (the same both ways round), or nothing when it is not on one mesh.
  std::optional<Key> key_of(const SurfaceHit& from, const SurfaceHit& to) const;

  const Scene* scene_;
  std::map<int, std::unique_ptr<EdgeGraph>> graphs_;
  mutable std::mutex known_mutex_;
  std::map<Key, std::optional<double>> known_;
  std::size_t solved_ = 0;
};

}  // namespace sketch::geodesic
