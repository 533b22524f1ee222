// SPDX-License-Identifier: GPL-3.0-or-later
// The 3D view: a VTK render window in a Qt widget, with sketch3d's own input handling.
//
// VTK's Qt adapter ignores tablet events and would map the mouse buttons to its own camera
// style, so every input event is handled here first. What a press does (draw, erase, select,
// rotate, pan, or the plane gizmo's, which VTK then gets) is press_action() of libsketch
// (sketch/strokes/press_action.h), for the mouse and the pen alike; the wheel zooms.
#pragma once

#include <QVTKOpenGLNativeWidget.h>
#include <vtkNew.h>
#include <vtkSmartPointer.h>
#include <QElapsedTimer>

#include <memory>
#include <vector>

#include "camera_controller.h"
#include "sketch/camera/camera.h"
#include "sketch/strokes/pen_sample.h"
#include "sketch/strokes/press_action.h"
#include "sketch/tablet/pressure_curve.h"

class vtkRenderer;
class vtkGenericOpenGLRenderWindow;
class QTabletEvent;
class QInputEvent;

namespace sketch::gui {

using ToolMode = sketch::Tool;

class SketchView : public QVTKOpenGLNativeWidget {
  Q_OBJECT
 public:
  explicit SketchView(QWidget* parent = nullptr);
  ~SketchView() override;

  vtkRenderer* renderer() const { return renderer_; }
  CameraController& camera_controller() { return *controller_; }
  /// The view's camera in the camera contract, viewport in device pixels.
  Camera camera() const;
  /// Qt logical widget coordinates -> display coordinates of the camera contract.
  PenSample to_display(double qt_x, double qt_y) const;

  ToolMode mode() const { return mode_; }
  void set_mode(ToolMode mode);
  /// The response to pen pressure (Edit › Pressure curve), for Qt tablet events and raw HID
  /// tablets alike (TabletPen reads it here).
  void set_pressure_curve(const tablet::PressureCurve& curve) { pressure_curve_ = curve; }
  const tablet::PressureCurve& pressure_curve() const { return pressure_curve_; }
  bool drawing() const { return stroke_active_; }

  /// Renders now, and records how long it took.
  void render();
  /// Renders once the event loop is free again: many requests between two frames give one
  /// frame, so fast pen input never waits for rendering.
  void request_render();
  /// Milliseconds each render() took, oldest first (the last 1000).
  const std::vector<double>& render_times() const { return render_ms_; }

 signals:
  void stroke_started(const sketch::PenSample& sample, const sketch::Camera& camera);
  void stroke_sample(const sketch::PenSample& sample);
  void stroke_finished();
  /// A click (or eraser dab) at display coordinates in Select or Erase mode.
  void picked(double x, double y, sketch::gui::ToolMode mode);
  void hovered(double x, double y);
  void camera_moved();
  /// The Landmark, Line and Angle tools: a press at display coordinates, the moves while it is
  /// held, and its release (mouse and pen alike).
  void point_pressed(double x, double y);
  void point_moved(double x, double y);
  void point_released();

 protected:
  bool event(QEvent* event) override;

 private:
  bool handle_mouse(QEvent* event);
  bool handle_tablet(QTabletEvent* event);
  /// Starts what a press does at `s` (display coordinates), mouse and pen alike; false when
  /// the press belongs to VTK (the plane gizmo).
  bool start_press(PressAction action, const PenSample& s, ulong timestamp);
  /// `timestamp`: the first event's, in milliseconds (QInputEvent::timestamp()).
  void begin_stroke(PenSample s, ulong timestamp);
  void add_sample(PenSample s);
  void end_stroke();
  /// Seconds from the stroke's first event to `event`, by the events' own timestamps.
  double sample_time(const QInputEvent* event) const;

  vtkNew<vtkGenericOpenGLRenderWindow> window_;
  vtkNew<vtkRenderer> renderer_;
  std::unique_ptr<CameraController> controller_;
  ToolMode mode_ = ToolMode::draw;
  tablet::PressureCurve pressure_curve_;

  enum class Drag { none, rotate, pan, draw, erase, point, pass_to_vtk };
  Drag drag_ = Drag::none;
  QPointF last_pos_;
  bool stroke_active_ = false;
  bool tablet_down_ = false;
  ulong stroke_start_ms_ = 0;  ///< timestamp of the stroke's first event
  bool render_pending_ = false;
  std::vector<double> render_ms_;
};

}  // namespace sketch::gui
