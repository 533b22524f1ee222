// SPDX-License-Identifier: GPL-3.0-or-later
// The Edit tool (K): the selected stroke's knots and tangent handles drawn over it; a knot
// pressed on is dragged over the stroke's surface (move_knot, sketch/editing/knot_editing.h),
// the whole drag one undo step. A press away from every knot selects the stroke under it.
#pragma once

#include <QObject>

#include <cstddef>
#include <functional>
#include <optional>

class vtkActor;
class vtkPolyData;

namespace sketch::gui {

class Session;
class SketchView;

class KnotTool : public QObject {
  Q_OBJECT
 public:
  /// `selected` gives the stroke selected in the app (an index into the document's strokes).
  KnotTool(Session& session, SketchView& view, std::function<std::optional<std::size_t>()> selected,
           QObject* parent = nullptr);
  ~KnotTool() override;

  void press(double x, double y);
  void move(double x, double y);
  void release();
  /// Draws the selected stroke's knots and handles while `on` (the Edit tool is chosen).
  void show(bool on);
  std::size_t knots_shown() const { return knots_shown_; }
  bool dragging() const { return dragging_.has_value(); }

 signals:
  /// A press away from the knots landed on this stroke (or on none): select it.
  void stroke_picked(std::optional<std::size_t> index);
  void message(const QString& text);

 private:
  Session& session_;
  SketchView& view_;
  std::function<std::optional<std::size_t>()> selected_;
  vtkActor* knots_actor_;
  vtkActor* handles_actor_;
  vtkPolyData* knots_;
  vtkPolyData* handles_;
  bool on_ = false;
  std::size_t knots_shown_ = 0;
  struct Drag {
    std::size_t stroke, knot;
    int serial;
  };
  std::optional<Drag> dragging_;
  int drag_serial_ = 0;
};

}  // namespace sketch::gui
