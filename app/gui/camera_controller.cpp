// SPDX-License-Identifier: GPL-3.0-or-later
#include "camera_controller.h"

#include <vtkCamera.h>
#include <vtkRenderer.h>

#include <algorithm>

namespace sketch::gui {
namespace {

Vec3d from(const double* p) {
  return {p[0], p[1], p[2]};
}

}  // namespace

vtkCamera* CameraController::camera() const {
  return renderer_->GetActiveCamera();
}

void CameraController::fit_clipping_range() {
  renderer_->ResetCameraClippingRange();
}

Camera CameraController::current() const {
  const int* size = renderer_->GetSize();
  return to_sketch(std::max(1, size[0]), std::max(1, size[1]));
}

void CameraController::rotate(double dx, double dy) {
  apply(orbit(current(), dx, dy));
}

void CameraController::pan(double dx, double dy, double viewport_height) {
  Camera c = current();
  c.viewport_height = viewport_height;
  apply(sketch::pan(c, dx, dy));
}

void CameraController::zoom(double factor) {
  apply(dolly(current(), factor));
}

void CameraController::reset(const WorldBounds& bounds) {
  if (!bounds.empty()) return apply(frame_bounds(current(), bounds));
  renderer_->ResetCamera();
  fit_clipping_range();
}

void CameraController::preset(ViewPreset view, const WorldBounds& bounds) {
  apply(standard_view(current(), view, bounds));
  reset(bounds);
}

Camera CameraController::to_sketch(double viewport_width, double viewport_height) const {
  vtkCamera* mc = camera();
  Camera s;
  s.position = from(mc->GetPosition());
  s.focal_point = from(mc->GetFocalPoint());
  s.view_up = from(mc->GetViewUp());
  s.view_angle = mc->GetViewAngle();
  s.parallel_projection = mc->GetParallelProjection() != 0;
  s.parallel_scale = mc->GetParallelScale();
  s.viewport_width = viewport_width;
  s.viewport_height = viewport_height;
  return s;
}

void CameraController::apply(const Camera& s) {
  vtkCamera* c = camera();
  c->SetPosition(s.position.x, s.position.y, s.position.z);
  c->SetFocalPoint(s.focal_point.x, s.focal_point.y, s.focal_point.z);
  c->SetViewUp(s.view_up.x, s.view_up.y, s.view_up.z);
  c->SetViewAngle(s.view_angle);
  c->SetParallelProjection(s.parallel_projection);
  c->SetParallelScale(s.parallel_scale);
  fit_clipping_range();
}

}  // namespace sketch::gui
