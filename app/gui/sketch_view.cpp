// SPDX-License-Identifier: GPL-3.0-or-later
#include "sketch_view.h"

#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkRenderer.h>
#include <QMouseEvent>
#include <QTabletEvent>
#include <QTimer>
#include <QWheelEvent>

#include <algorithm>
#include <cmath>
#include <optional>

namespace sketch::gui {
namespace {

/// The buttons a press can mean something with; none for the others.
std::optional<PressButton> press_button(Qt::MouseButton button) {
  switch (button) {
    case Qt::LeftButton:
      return PressButton::left;
    case Qt::MiddleButton:
      return PressButton::middle;
    case Qt::RightButton:
      return PressButton::right;
    default:
      return std::nullopt;
  }
}

}  // namespace

SketchView::SketchView(QWidget* parent) : QVTKOpenGLNativeWidget(parent) {
  setRenderWindow(window_.Get());
  window_->AddRenderer(renderer_);
  renderer_->SetBackground(0.16, 0.17, 0.19);
  renderer_->SetBackground2(0.32, 0.34, 0.38);
  renderer_->GradientBackgroundOn();
  controller_ = std::make_unique<CameraController>(renderer_);
  setAttribute(Qt::WA_TabletTracking);
  setMouseTracking(true);
  setFocusPolicy(Qt::StrongFocus);
}

SketchView::~SketchView() = default;

void SketchView::render() {
  QElapsedTimer timer;
  timer.start();
  render_pending_ = false;
  window_->Render();
  if (render_ms_.size() >= 1000) render_ms_.erase(render_ms_.begin());
  render_ms_.push_back(timer.nsecsElapsed() * 1e-6);
}

void SketchView::request_render() {
  if (render_pending_) return;
  render_pending_ = true;
  QTimer::singleShot(0, this, [this] {
    if (render_pending_) render();
  });
}

Camera SketchView::camera() const {
  const double dpr = devicePixelRatioF();
  return controller_->to_sketch(width() * dpr, height() * dpr);
}

PenSample SketchView::to_display(double qt_x, double qt_y) const {
  const double dpr = devicePixelRatioF();
  PenSample s;
  s.x = qt_x * dpr;
  s.y = (height() - qt_y) * dpr;
  return s;
}

void SketchView::set_mode(ToolMode mode) {
  if (stroke_active_) end_stroke();
  mode_ = mode;
  const bool aims = mode == ToolMode::draw || mode == ToolMode::landmark ||
                    mode == ToolMode::line || mode == ToolMode::angle || mode == ToolMode::geodesic;
  setCursor(aims ? Qt::CrossCursor : Qt::ArrowCursor);
}

double SketchView::sample_time(const QInputEvent* event) const {
  // When the event happened (the window system's clock), not when it is handled: events queue
  // up while a frame renders. An event stamped before the first one counts as the start.
  const auto ms = static_cast<qint64>(event->timestamp()) - static_cast<qint64>(stroke_start_ms_);
  return static_cast<double>(std::max<qint64>(ms, 0)) / 1000.0;
}

void SketchView::begin_stroke(PenSample s, ulong timestamp) {
  stroke_start_ms_ = timestamp;
  s.time = 0;
  stroke_active_ = true;
  emit stroke_started(s, camera());
}

void SketchView::add_sample(PenSample s) {
  if (stroke_active_) emit stroke_sample(s);
}

void SketchView::end_stroke() {
  if (!stroke_active_) return;
  stroke_active_ = false;
  emit stroke_finished();
}

bool SketchView::event(QEvent* event) {
  switch (event->type()) {
    case QEvent::TabletPress:
    case QEvent::TabletMove:
    case QEvent::TabletRelease:
      return handle_tablet(static_cast<QTabletEvent*>(event));
    case QEvent::MouseButtonPress:
    case QEvent::MouseButtonRelease:
    case QEvent::MouseMove:
    case QEvent::MouseButtonDblClick:
    case QEvent::Wheel:
      if (handle_mouse(event)) return true;
      break;  // Plane mode, left button: VTK's widgets take it
    default:
      break;
  }
  return QVTKOpenGLNativeWidget::event(event);
}

bool SketchView::start_press(PressAction action, const PenSample& s, ulong timestamp) {
  switch (action) {
    case PressAction::rotate:
      drag_ = Drag::rotate;
      break;
    case PressAction::pan:
      drag_ = Drag::pan;
      break;
    case PressAction::draw:
      drag_ = Drag::draw;
      begin_stroke(s, timestamp);
      break;
    case PressAction::erase:
      drag_ = Drag::erase;
      emit picked(s.x, s.y, ToolMode::erase);
      break;
    case PressAction::select:
      drag_ = Drag::none;
      emit picked(s.x, s.y, ToolMode::select);
      break;
    case PressAction::place_point:
      drag_ = Drag::point;
      emit point_pressed(s.x, s.y);
      break;
    case PressAction::move_plane:
      drag_ = Drag::pass_to_vtk;
      return false;
    case PressAction::none:
      break;
  }
  return true;
}

bool SketchView::handle_mouse(QEvent* event) {
  if (event->type() == QEvent::Wheel) {
    const auto* w = static_cast<QWheelEvent*>(event);
    controller_->zoom(std::pow(1.1, w->angleDelta().y() / 120.0));
    request_render();
    emit camera_moved();
    return true;
  }
  auto* m = static_cast<QMouseEvent*>(event);
  // Mouse events Qt makes from a pen we already handled as tablet events.
  if (m->source() != Qt::MouseEventNotSynthesized && tablet_down_) return true;
  const QPointF pos = m->localPos();
  if (event->type() == QEvent::MouseButtonPress || event->type() == QEvent::MouseButtonDblClick) {
    last_pos_ = pos;
    const auto button = press_button(m->button());
    if (!button) return true;
    PenSample s = to_display(pos.x(), pos.y());
    s.pressure = 1.0;  // the mouse draws with constant pressure
    return start_press(press_action(mode_, Pointer::mouse, *button), s, m->timestamp());
  }
  if (event->type() == QEvent::MouseMove) {
    const double dpr = devicePixelRatioF();
    const QPointF d = (pos - last_pos_) * dpr;
    last_pos_ = pos;
    const PenSample s = to_display(pos.x(), pos.y());
    switch (drag_) {
      case Drag::rotate:
        controller_->rotate(d.x(), -d.y());
        request_render();
        emit camera_moved();
        break;
      case Drag::pan:
        controller_->pan(d.x(), -d.y(), height() * dpr);
        request_render();
        emit camera_moved();
        break;
      case Drag::draw: {
        PenSample p = s;
        p.pressure = 1.0;
        p.time = sample_time(m);
        add_sample(p);
        break;
      }
      case Drag::erase:
        emit picked(s.x, s.y, ToolMode::erase);
        break;
      case Drag::point:
        emit point_moved(s.x, s.y);
        break;
      case Drag::pass_to_vtk:
        return false;
      case Drag::none:
        break;
    }
    emit hovered(s.x, s.y);
    return true;
  }
  // Release.
  const bool to_vtk = drag_ == Drag::pass_to_vtk;
  if (drag_ == Drag::draw) end_stroke();
  if (drag_ == Drag::point) emit point_released();
  drag_ = Drag::none;
  return !to_vtk;
}

bool SketchView::handle_tablet(QTabletEvent* t) {
  t->accept();
  const QPointF pos = t->posF();
  PenSample s = to_display(pos.x(), pos.y());
  s.pressure = pressure_curve_(t->pressure());
  s.tilt_x = t->xTilt();
  s.tilt_y = -t->yTilt();  // Qt's y tilt points down the screen; ours up, like display y
  const Pointer pointer =
      t->pointerType() == QTabletEvent::Eraser ? Pointer::eraser_end : Pointer::pen_tip;
  switch (t->type()) {
    case QEvent::TabletPress:
      tablet_down_ = true;
      start_press(press_action(mode_, pointer), s, t->timestamp());
      break;
    case QEvent::TabletMove:
      if (drag_ == Drag::draw) {
        s.time = sample_time(t);
        add_sample(s);
      } else if (drag_ == Drag::erase) {
        emit picked(s.x, s.y, ToolMode::erase);
      } else if (drag_ == Drag::point) {
        emit point_moved(s.x, s.y);
      }
      emit hovered(s.x, s.y);
      break;
    default:  // release: its pressure is 0, so it ends the stroke without adding a sample
      if (drag_ == Drag::draw) end_stroke();
      if (drag_ == Drag::point) emit point_released();
      drag_ = Drag::none;
      tablet_down_ = false;
      break;
  }
  return true;
}

}  // namespace sketch::gui
