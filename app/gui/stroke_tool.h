// SPDX-License-Identifier: GPL-3.0-or-later
// Drawing: pen samples from the view are projected into the scene as they arrive, the curve is
// fitted and shown live (LivePreview: a bounded refit per sample), and the finished stroke is
// fitted whole and enters the document as one undoable step.
// Also measures the latency from a sample to the updated curve.
#pragma once

#include <QObject>

#include <memory>
#include <optional>
#include <vector>

#include "live_preview.h"
#include "sketch/camera/camera.h"
#include "sketch/strokes/pen_sample.h"
#include "sketch/strokes/projection.h"

namespace sketch::gui {

class Session;
class SceneActors;
class SketchView;

struct LatencyStats {
  std::size_t samples = 0;
  double p50_ms = 0, p95_ms = 0, max_ms = 0;
};

/// Median, 95th percentile and maximum of a list of milliseconds.
LatencyStats stats_of(std::vector<double> ms);

/// The fitting the live preview did for the stroke in progress (or the last one).
using PreviewWork = LivePreview::Work;

class StrokeTool : public QObject {
  Q_OBJECT
 public:
  StrokeTool(Session& session, SceneActors& actors, SketchView& view);
  ~StrokeTool() override;

  void begin(const PenSample& sample, const Camera& camera);
  void add(const PenSample& sample);
  void finish();

  /// Latency from a sample to the updated curve (projection + fit + VTK pipeline update) over
  /// the samples of the last stroke.
  LatencyStats last_latency() const;
  /// Milliseconds to project and fit the last finished stroke.
  double last_stroke_ms() const { return last_stroke_ms_; }
  PreviewWork preview_work() const { return preview_ ? preview_->work() : PreviewWork{}; }
  /// The live preview of the stroke in progress: world points on the fitted curve, before the
  /// display lifts them towards the eye.
  std::vector<Vec3d> preview_points() const {
    return preview_ ? preview_->points() : std::vector<Vec3d>{};
  }

 signals:
  void stroke_added(std::size_t index);
  void stroke_missed();  ///< finished without a single point on any surface

 private:
  void update_preview(std::size_t first_changed);

  Session& session_;
  SceneActors& actors_;
  SketchView& view_;
  std::unique_ptr<StrokeProjector> projector_;
  Camera camera_;
  std::vector<PenSample> samples_;
  std::vector<double> latency_ms_;
  double last_stroke_ms_ = 0;
  std::unique_ptr<LivePreview> preview_;
};

}  // namespace sketch::gui
