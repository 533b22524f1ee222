// SPDX-License-Identifier: BSD-3-Clause
// Projecting a stroke into the scene: one point per sample (or a miss), grouped into pieces.
#pragma once

#include <cstddef>
#include <optional>
#include <span>
#include <vector>

#include "sketch/camera/camera.h"
#include "sketch/strokes/pen_sample.h"
#include "sketch/strokes/scene.h"
#include "sketch/strokes/stroke.h"
#include "sketch/strokes/surface_hit.h"

namespace sketch {

/// A run of consecutive samples that all have points: first..last inclusive.
struct StrokePiece {
  std::size_t first = 0;
  std::size_t last = 0;
  std::size_t size() const { return last - first + 1; }
  bool operator==(const StrokePiece&) const = default;
};

struct ProjectedStroke {
  /// One entry per sample; nullopt where the sample landed nowhere.
  std::vector<std::optional<SurfaceHit>> points;
  /// The pieces the stroke splits into (at misses and at depth jumps), in order.
  std::vector<StrokePiece> pieces;

  std::size_t hit_count() const;
};

/// Projects samples one at a time, as the pen moves (the desktop app), or all at once.
class StrokeProjector {
 public:
  /// The scene must outlive the projector.
  StrokeProjector(const Scene& scene, const Camera& camera, const StrokeSettings& settings);

  /// Adds one sample. Returns the index of the first sample whose point changed: normally the
  /// new sample's index; 0 when placement "first hit depth" finds its plane and places the
  /// samples that came before.
  std::size_t add(const PenSample& sample);
  /// Adds samples as add() one by one would (the same points and pieces), with their rays
  /// traced together (Scene::intersect_all): a whole stroke at once, as a replay or a refit.
  void add_all(std::span<const PenSample> samples);

  const ProjectedStroke& result() const { return result_; }
  ProjectedStroke take() { return std::move(result_); }

 private:
  std::optional<SurfaceHit> on_view_plane(const RayD& ray, double depth) const;
  /// The hit of each ray for the placement (before the view plane of "first hit depth").
  void cast(std::span<const RayD> rays, std::span<std::optional<SurfaceHit>> hits) const;
  /// The rest of add(), given the sample's ray and its hit.
  std::size_t place(const PenSample& sample, const RayD& ray, const std::optional<SurfaceHit>& hit);
  double depth_of(const Vec3d& p) const;
  void append(std::size_t index, const std::optional<SurfaceHit>& point, bool new_piece);

  const Scene& scene_;
  CameraRays rays_;  ///< the camera, its frame, and the ray through each sample
  StrokeSettings settings_;
  SurfaceFilter mesh_filter_, plane_filter_, any_filter_;
  std::vector<PenSample> samples_;
  ProjectedStroke result_;
  bool piece_open_ = false;
  std::optional<double> view_depth_;  ///< first-hit-depth plane, once found
  std::optional<double> last_hit_depth_;
};

ProjectedStroke project_stroke(const Scene& scene, const Stroke& stroke);

/// A point for display: the hit moved along its normal by `settings.display_offset_px` pixel
/// footprints at its depth, so it is not hidden by the surface it lies on. Points on planes and
/// meshes are offset; view-plane points are returned as they are.
Vec3d display_point(const SurfaceHit& hit, const Camera& camera, const StrokeSettings& settings);

}  // namespace sketch
