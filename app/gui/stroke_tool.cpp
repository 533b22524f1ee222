// SPDX-License-Identifier: GPL-3.0-or-later
#include "stroke_tool.h"

#include <QElapsedTimer>

#include <algorithm>

#include "document_commands.h"
#include "scene_actors.h"
#include "session.h"
#include "sketch/strokes/active_plane.h"
#include "sketch/strokes/curve.h"
#include "sketch/strokes/drawn_stroke.h"
#include "sketch_view.h"

namespace sketch::gui {
namespace {

StrokeSettings settings_for(const Session& session) {
  return on_active_plane(session.settings, session.scene(), session.active_plane);
}

}  // namespace

StrokeTool::StrokeTool(Session& session, SceneActors& actors, SketchView& view)
    : session_(session), actors_(actors), view_(view) {}

StrokeTool::~StrokeTool() = default;

void StrokeTool::begin(const PenSample& sample, const Camera& camera) {
  camera_ = camera;
  samples_.clear();
  latency_ms_.clear();
  projector_ = std::make_unique<StrokeProjector>(session_.scene(), camera_, settings_for(session_));
  preview_ = std::make_unique<LivePreview>(camera_, settings_for(session_));
  add(sample);
}

void StrokeTool::add(const PenSample& sample) {
  if (!projector_) return;
  QElapsedTimer timer;
  timer.start();
  samples_.push_back(sample);
  update_preview(projector_->add(sample));
  latency_ms_.push_back(timer.nsecsElapsed() * 1e-6);
  view_.request_render();
}

void StrokeTool::update_preview(std::size_t first_changed) {
  // The live curve, as a thin line over the surface; the finished stroke is drawn with its width
  // instead. Only its end changes with every sample: the settled part is sent again only when
  // it grew.
  const auto lifted = [this](const std::vector<Vec3d>& points) {
    // A little towards the eye, so the surface does not hide the line.
    std::vector<Vec3d> line;
    line.reserve(points.size());
    for (const Vec3d& p : points)
      line.push_back(p + (camera_.position - p) * 2e-3);
    return line;
  };
  if (preview_->update(projector_->result(), samples_, first_changed))
    actors_.set_preview(lifted(preview_->settled()));
  actors_.set_preview_tail(lifted(preview_->tail()));
}

void StrokeTool::finish() {
  if (!projector_) return;
  projector_.reset();
  actors_.set_preview({});
  actors_.set_preview_tail({});
  QElapsedTimer timer;
  timer.start();
  Stroke stroke{samples_, camera_, settings_for(session_)};
  DrawnStroke drawn = draw_stroke(session_.scene(), std::move(stroke));
  last_stroke_ms_ = timer.nsecsElapsed() * 1e-6;
  if (drawn.projection.hit_count() == 0) {
    view_.request_render();
    emit stroke_missed();
    return;
  }
  drawn.color = session_.color;
  session_.undo_stack()->push(new AddStrokeCommand(session_, std::move(drawn)));
  emit stroke_added(session_.document().strokes.size() - 1);
}

LatencyStats StrokeTool::last_latency() const {
  return stats_of(latency_ms_);
}

LatencyStats stats_of(std::vector<double> v) {
  LatencyStats s;
  if (v.empty()) return s;
  std::sort(v.begin(), v.end());
  s.samples = v.size();
  s.p50_ms = v[v.size() / 2];
  s.p95_ms = v[std::min(v.size() - 1, v.size() * 95 / 100)];
  s.max_ms = v.back();
  return s;
}

}  // namespace sketch::gui
