// SPDX-License-Identifier: GPL-3.0-or-later
// The drawing-planes panel: several planes, one active; numeric point and normal; presets
// (front, side, top, facing the view); through the picked point; along the surface normal at
// the picked point; fit to the selected stroke; add and remove. Each change is undoable.
#pragma once

#include <QDockWidget>

#include <array>
#include <functional>
#include <optional>

#include "sketch/camera/camera.h"
#include "sketch/geometry/plane.h"
#include "sketch/strokes/surface_hit.h"

class QComboBox;
class QDoubleSpinBox;

namespace sketch::gui {

class Session;

class PlanePanel : public QDockWidget {
  Q_OBJECT
 public:
  /// `view_camera` gives the current view; `selected_stroke` the stroke selected in the Annotations
  /// panel.
  PlanePanel(Session& session, std::function<Camera()> view_camera,
             std::function<std::optional<std::size_t>()> selected_stroke, QWidget* parent);

  /// The last point picked on a surface (Select mode click).
  void set_picked(const std::optional<SurfaceHit>& hit) { picked_ = hit; }
  void refresh();

  // The operations behind the buttons, usable from shortcuts and tests.
  void preset(const Vec3d& normal, const QString& name);
  void facing_view();
  void through_picked_point();
  void along_picked_normal();
  void fit_to_selected_stroke();
  void add_plane();
  void remove_plane();

 signals:
  void message(const QString& text);

 private:
  void set_active(const DrawingPlane& plane, const QString& what);
  /// The active plane, or a new one at new_plane_point() when the document has none.
  DrawingPlane active_or_new() const;
  void apply_numbers();

  Session& session_;
  std::function<Camera()> view_camera_;
  std::function<std::optional<std::size_t>()> selected_stroke_;
  std::optional<SurfaceHit> picked_;
  QComboBox* planes_;
  std::array<QDoubleSpinBox*, 6> numbers_{};
  bool refreshing_ = false;
};

}  // namespace sketch::gui
