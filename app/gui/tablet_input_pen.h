// SPDX-License-Identifier: GPL-3.0-or-later
// Tablet reports (u, v in 0..1 on the tablet) as pen input of the view: the area mapping puts
// them on the view's viewport (letterboxed, aspect preserved), the app's pressure curve shapes
// the pressure, and the view's own signals carry them, so they take exactly the path of live
// Qt tablet input: tip down -> stroke_started, moves with the tip down -> stroke_sample, tip up
// -> stroke_finished; the eraser end (or Erase mode) -> picked(erase); in range -> hovered.
// What a pen press does is press_action() (sketch/strokes/press_action.h), as for the mouse.
#pragma once

#include "sketch/strokes/pen_sample.h"
#include "sketch/strokes/press_action.h"
#include "sketch/tablet/area_mapping.h"
#include "sketch/tablet/pen_fields.h"
#include "sketch/tablet/tablet_report.h"
#include "sketch/tablet/tablet_session.h"

namespace sketch::gui {

class SketchView;

/// The mapping of one pen report layout onto the whole viewport of `view` (display
/// coordinates, device pixels), letterboxed with the tablet's aspect.
tablet::AreaMapping view_area_mapping(const SketchView& view,
                                      const tablet::PenReportLayout& layout);

class TabletPen {
 public:
  explicit TabletPen(SketchView& view);
  TabletPen(const TabletPen&) = delete;
  TabletPen& operator=(const TabletPen&) = delete;

  /// The field map of the reports that follow (a new device or recording).
  void set_map(const tablet::PenFieldMap& map);
  /// One decoded report, in order, on the UI thread.
  void feed(const tablet::TabletReport& report);
  /// Ends the stroke (or erasing) in progress, if any: the stroke is kept, as when the pen is
  /// lifted. For an unplugged device, the end of a replay, or switching sources.
  void finish();
  bool in_stroke() const { return tracker_.in_stroke(); }

  /// The view sample of a report (display coordinates, curved pressure, seconds since
  /// `time_origin`).
  PenSample sample_of(const tablet::TabletReport& report, double time_origin) const;

 private:
  void begin(const tablet::TabletReport& r);
  void sample(const tablet::TabletReport& r);
  void end();

  SketchView& view_;
  tablet::PenFieldMap map_;
  tablet::TabletCallbacks callbacks_;  // before tracker_, which keeps a reference to it
  tablet::StrokeTracker tracker_;
  PressAction action_ = PressAction::none;  ///< of the stroke in progress: none, draw or erase
  bool first_sample_ = false;
  double time_origin_ = 0;
};

}  // namespace sketch::gui
