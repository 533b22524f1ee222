// SPDX-License-Identifier: GPL-3.0-or-later
// Exact distances along a scene's meshes for the measurements table: the windowed geodesic
// between two points, with each mesh's graphs built once and each answer kept.
#pragma once

#include <map>
#include <memory>
#include <optional>
#include <tuple>

#include "sketch/annotations/measurements.h"
#include "sketch/geodesics/edge_graph.h"
#include "sketch/strokes/scene.h"

namespace sketch::geodesic {

/// The shortest distance along the surface between two points on one mesh of `scene`
/// (windowed_shortest_path, world length through the mesh's placement), for measure_document.
/// Keeps each mesh's EdgeGraph and every distance asked for, so measuring a document again
/// after an edit only solves the new pairs. `scene` must outlive it; it is not thread-safe.
class SurfaceDistances {
 public:
  explicit SurfaceDistances(const Scene& scene) : scene_(&scene) {}

  /// Nothing when the points are not on one mesh, or no path joins them.
  std::optional<double> operator()(const SurfaceHit& from, const SurfaceHit& to);
  /// This object as measure_document's argument (it must outlive the function).
  SurfaceDistance function() {
    return [this](const SurfaceHit& a, const SurfaceHit& b) { return (*this)(a, b); };
  }
  std::size_t solved() const { return solved_; }  ///< exact solves run (answers not kept)

 private:
  using Key = std::tuple<int, std::int64_t, double, double, std::int64_t, double, double>;
  const Scene* scene_;
  std::map<int, std::unique_ptr<EdgeGraph>> graphs_;
  std::map<Key, std::optional<double>> known_;
  std::size_t solved_ = 0;
};

}  // namespace sketch::geodesic
