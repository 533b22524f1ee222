// SPDX-License-Identifier: GPL-3.0-or-later
#include "tablet_input_pen.h"

#include <algorithm>

#include "sketch_view.h"

namespace sketch::gui {

using namespace sketch::tablet;

AreaMapping view_area_mapping(const SketchView& view, const PenReportLayout& layout) {
  const Camera cam = view.camera();
  AreaMappingSettings s;
  s.target = {0, 0, std::max(1.0, cam.viewport_width), std::max(1.0, cam.viewport_height)};
  s.tablet_aspect = tablet_aspect(layout);
  s.preserve_aspect = true;
  return AreaMapping(s);
}

TabletPen::TabletPen(SketchView& view) : view_(view), tracker_(callbacks_) {
  callbacks_.on_stroke_begin = [this](const TabletReport& r) { begin(r); };
  callbacks_.on_stroke_sample = [this](const TabletReport& r) { sample(r); };
  callbacks_.on_stroke_end = [this](StrokeEnd) { end(); };
}

void TabletPen::set_map(const PenFieldMap& map) {
  finish();
  map_ = map;
}

PenSample TabletPen::sample_of(const TabletReport& report, double time_origin) const {
  const PenReportLayout* layout = map_.find(report.report_id);
  const AreaMapping mapping = view_area_mapping(view_, layout ? *layout : PenReportLayout{});
  return to_pen_sample(report, mapping, view_.pressure_curve(), time_origin);
}

void TabletPen::feed(const TabletReport& report) {
  if (report.kind != DigitizerKind::pen) return;  // touch does not draw (nor hover)
  tracker_.feed(report);
  if (report.in_range) {
    const PenSample s = sample_of(report, 0);
    emit view_.hovered(s.x, s.y);
  }
}

void TabletPen::finish() {
  tracker_.finish(StrokeEnd::interrupted);
}

void TabletPen::begin(const TabletReport& r) {
  time_origin_ = r.time;
  first_sample_ = true;
  const PenSample s = sample_of(r, time_origin_);
  action_ = press_action(view_.mode(), r.eraser_end() ? Pointer::eraser_end : Pointer::pen_tip);
  // (A mouse stroke in progress keeps the stroke tool; this pen stroke is then ignored.)
  if (action_ == PressAction::draw && view_.drawing()) action_ = PressAction::none;
  if (action_ == PressAction::select) {
    action_ = PressAction::none;  // a select is one pick: the moves that follow do nothing
    emit view_.picked(s.x, s.y, ToolMode::select);
  }
  if (action_ == PressAction::place_point) emit view_.point_pressed(s.x, s.y);
}

void TabletPen::sample(const TabletReport& r) {
  const PenSample s = sample_of(r, time_origin_);
  const bool first = first_sample_;
  first_sample_ = false;
  switch (action_) {
    case PressAction::draw:
      if (first)
        emit view_.stroke_started(s, view_.camera());
      else
        emit view_.stroke_sample(s);
      break;
    case PressAction::erase:
      emit view_.picked(s.x, s.y, ToolMode::erase);
      break;
    case PressAction::place_point:
      if (!first) emit view_.point_moved(s.x, s.y);
      break;
    default:
      break;
  }
}

void TabletPen::end() {
  if (action_ == PressAction::draw) emit view_.stroke_finished();
  if (action_ == PressAction::place_point) emit view_.point_released();
  action_ = PressAction::none;
}

}  // namespace sketch::gui
