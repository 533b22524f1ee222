#include "camera_controller.h"

#include <vtkCamera.h>
#include <vtkRenderer.h>

#include <algorithm>
#include <cmath>

namespace sketch::gui {
namespace {

constexpr double kDegreesPerPixel = 0.4;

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

void CameraController::rotate(double dx, double dy) {
  vtkCamera* c = camera();
  c->Azimuth(-dx * kDegreesPerPixel);
  c->Elevation(-dy * kDegreesPerPixel);
  c->OrthogonalizeViewUp();
  fit_clipping_range();
}

void CameraController::pan(double dx, double dy, double viewport_height) {
  vtkCamera* c = camera();
  const Vec3d position = from(c->GetPosition()), focal = from(c->GetFocalPoint());
  const double distance = length(focal - position);
  const double pixel =
      c->GetParallelProjection()
          ? 2 * c->GetParallelScale() / viewport_height
          : 2 * distance * std::tan(c->GetViewAngle() * M_PI / 360) / viewport_height;
  const Vec3d w = normalize(focal - position);
  const Vec3d u = normalize(cross(w, from(c->GetViewUp())));
  const Vec3d v = cross(u, w);
  const Vec3d shift = (u * -dx + v * -dy) * pixel;
  const Vec3d p = position + shift, f = focal + shift;
  c->SetPosition(p.x, p.y, p.z);
  c->SetFocalPoint(f.x, f.y, f.z);
  fit_clipping_range();
}

void CameraController::zoom(double factor) {
  vtkCamera* c = camera();
  if (c->GetParallelProjection())
    c->SetParallelScale(c->GetParallelScale() / factor);
  else
    c->Dolly(factor);
  fit_clipping_range();
}

void CameraController::reset(const WorldBounds& bounds) {
  if (bounds.empty()) {
    renderer_->ResetCamera();
  } else {
    double b[6] = {bounds.lower.x, bounds.upper.x, bounds.lower.y,
                   bounds.upper.y, bounds.lower.z, bounds.upper.z};
    renderer_->ResetCamera(b);
  }
  fit_clipping_range();
}

void CameraController::preset(ViewPreset view, const WorldBounds& bounds) {
  vtkCamera* c = camera();
  Vec3d dir{0, 0, 1}, up{0, 1, 0};
  switch (view) {
    case ViewPreset::front:
      dir = {0, 0, 1};
      break;
    case ViewPreset::back:
      dir = {0, 0, -1};
      break;
    case ViewPreset::right:
      dir = {1, 0, 0};
      break;
    case ViewPreset::left:
      dir = {-1, 0, 0};
      break;
    case ViewPreset::top:
      dir = {0, 1, 0}, up = {0, 0, -1};
      break;
    case ViewPreset::bottom:
      dir = {0, -1, 0}, up = {0, 0, 1};
      break;
  }
  const Vec3d focal = bounds.empty() ? Vec3d{} : bounds.center();
  const Vec3d pos = focal + dir;
  c->SetFocalPoint(focal.x, focal.y, focal.z);
  c->SetPosition(pos.x, pos.y, pos.z);
  c->SetViewUp(up.x, up.y, up.z);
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
