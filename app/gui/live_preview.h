// SPDX-License-Identifier: GPL-3.0-or-later
// The live curve of the stroke being drawn, fitted as the pen moves with a bounded amount of work
// per sample however long the stroke gets (refitting the whole stroke on every sample made a long
// stroke quadratic).
//
// The last piece of the projected stroke (the one the pen is on) is cut into chunks of `chunk`
// samples plus one, consecutive chunks sharing their end sample. Each new sample refits only the
// open chunk at the end; once it is full it is fitted a last time and settles. The fit keeps the
// chunk's end points, so the chunks join at those samples' exact hits. Each chunk is fitted
// (fit_piece) with the tolerance and spacing of the stroke's settings at its own depth. This is
// only the preview: the finished stroke is fitted whole, as before (draw_stroke, fit_stroke).
#pragma once

#include <cstddef>
#include <vector>

#include "sketch/camera/camera.h"
#include "sketch/strokes/pen_sample.h"
#include "sketch/strokes/projection.h"
#include "sketch/strokes/stroke.h"

namespace sketch::gui {

class LivePreview {
 public:
  struct Work {
    std::size_t fits = 0;        ///< fit_piece calls
    std::size_t points = 0;      ///< placed points given to them, in all
    std::size_t max_points = 0;  ///< the most given to one call
  };

  /// `chunk` >= 2.
  LivePreview(const Camera& camera, const StrokeSettings& settings, std::size_t chunk = 64);

  /// Brings the preview up to date after a sample was added: `projected` and `samples` are the
  /// projector's result and the samples so far, `first_changed` what StrokeProjector::add
  /// returned. Returns true when settled() changed.
  bool update(const ProjectedStroke& projected, const std::vector<PenSample>& samples,
              std::size_t first_changed);

  /// Points on the settled chunks' curves, in order (world, on the surfaces).
  const std::vector<Vec3d>& settled() const { return settled_; }
  /// Points on the open chunk's curve; it starts where settled() ends, when both have points.
  const std::vector<Vec3d>& tail() const { return tail_; }
  /// settled() then tail(), without the shared point twice.
  std::vector<Vec3d> points() const;
  const Work& work() const { return work_; }

 private:
  /// The fitted curve through the placed points of samples [first, last], evaluated.
  std::vector<Vec3d> fit(const ProjectedStroke& projected, const std::vector<PenSample>& samples,
                         std::size_t first, std::size_t last);

  Camera camera_;
  StrokeSettings settings_;
  std::size_t chunk_;
  bool started_ = false;
  std::size_t piece_first_ = 0;  ///< first sample of the piece shown
  std::size_t chunk_first_ = 0;  ///< first sample of the open chunk
  std::size_t tail_last_ = 0;    ///< last sample of the piece when tail_ was fitted
  std::vector<Vec3d> settled_, tail_;
  Work work_;
};

}  // namespace sketch::gui
