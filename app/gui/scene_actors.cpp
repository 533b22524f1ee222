// SPDX-License-Identifier: GPL-3.0-or-later
#include "scene_actors.h"

#include <vtkActor.h>
#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkMatrix4x4.h>
#include <vtkPlaneSource.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkRibbonFilter.h>
#include <vtkTubeFilter.h>

#include <algorithm>

namespace sketch::gui {

Vec3d display_origin(const std::vector<Vec3d>& points) {
  WorldBounds b;
  for (const Vec3d& p : points)
    if (is_finite(p)) b.grow(p);
  return b.empty() ? Vec3d{} : choose_origin(b);
}

vtkSmartPointer<vtkPolyData> polyline(const std::vector<Vec3d>& points,
                                      const std::vector<double>& widths, const Vec3d& origin) {
  vtkNew<vtkPoints> pts;
  pts->SetNumberOfPoints(static_cast<vtkIdType>(points.size()));
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Vec3d p = points[i] - origin;
    pts->SetPoint(static_cast<vtkIdType>(i), p.x, p.y, p.z);
  }
  vtkNew<vtkCellArray> lines;
  lines->InsertNextCell(static_cast<vtkIdType>(points.size()));
  for (std::size_t i = 0; i < points.size(); ++i)
    lines->InsertCellPoint(static_cast<vtkIdType>(i));
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  poly->SetPoints(pts);
  poly->SetLines(lines);
  if (!widths.empty()) {
    vtkNew<vtkDoubleArray> w;
    w->SetName("width");
    w->SetNumberOfValues(static_cast<vtkIdType>(widths.size()));
    for (std::size_t i = 0; i < widths.size(); ++i)
      w->SetValue(static_cast<vtkIdType>(i), widths[i]);
    poly->GetPointData()->SetScalars(w);
  }
  return poly;
}

SceneActors::SceneActors(vtkRenderer* renderer) : renderer_(renderer) {}

SceneActors::~SceneActors() = default;

void SceneActors::add_mesh(vtkPolyData* surface, const AffineTransform& placement) {
  vtkNew<vtkMatrix4x4> matrix;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 4; ++c)
      matrix->SetElement(r, c, placement.m[static_cast<std::size_t>(4 * r + c)]);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(surface);
  mapper->ScalarVisibilityOff();
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->SetUserMatrix(matrix);
  actor->GetProperty()->SetColor(0.86, 0.84, 0.78);
  actor->GetProperty()->SetSpecular(0.15);
  actor->PickableOff();
  renderer_->AddActor(actor);
  meshes_.push_back(actor);
}

void SceneActors::clear_meshes() {
  for (auto& a : meshes_)
    renderer_->RemoveActor(a);
  meshes_.clear();
}

void SceneActors::set_planes(const std::vector<DrawingPlane>& planes, int active,
                             const WorldBounds& scene_bounds) {
  for (auto& a : planes_)
    renderer_->RemoveActor(a);
  planes_.clear();
  const double extent =
      scene_bounds.empty() ? 1.0 : std::max(1e-6, length(scene_bounds.diagonal())) * 0.75;
  for (std::size_t i = 0; i < planes.size(); ++i) {
    const DrawingPlane& p = planes[i];
    Vec3d u, v;
    p.axes(u, v);
    const double hw = p.bounded() ? p.half_width : extent;
    const double hh = p.bounded() ? p.half_height : extent;
    const Vec3d o = p.point - u * hw - v * hh, p1 = o + u * (2 * hw), p2 = o + v * (2 * hh);
    const bool is_active = static_cast<int>(i) == active;
    for (int pass = 0; pass < 2; ++pass) {
      vtkNew<vtkPlaneSource> source;
      source->SetOrigin(o.x, o.y, o.z);
      source->SetPoint1(p1.x, p1.y, p1.z);
      source->SetPoint2(p2.x, p2.y, p2.z);
      source->SetResolution(pass == 0 ? 1 : 20, pass == 0 ? 1 : 20);
      source->SetOutputPointsPrecision(vtkAlgorithm::DOUBLE_PRECISION);
      vtkNew<vtkPolyDataMapper> mapper;
      mapper->SetInputConnection(source->GetOutputPort());
      auto actor = vtkSmartPointer<vtkActor>::New();
      actor->SetMapper(mapper);
      actor->PickableOff();
      auto* prop = actor->GetProperty();
      prop->SetColor(is_active ? 0.35 : 0.5, is_active ? 0.65 : 0.55, is_active ? 1.0 : 0.6);
      prop->LightingOff();
      if (pass == 0) {
        prop->SetOpacity(is_active ? 0.12 : 0.06);
      } else {
        prop->SetRepresentationToWireframe();
        prop->SetOpacity(is_active ? 0.45 : 0.2);
      }
      renderer_->AddActor(actor);
      planes_.push_back(actor);
    }
  }
}

void SceneActors::set_strokes(const std::vector<DisplayCurve>& curves, StrokeStyle style,
                              const Vec3d& view_direction) {
  for (auto& a : strokes_)
    renderer_->RemoveActor(a);
  strokes_.clear();
  ribbons_.clear();
  view_direction_ = view_direction;
  for (const DisplayCurve& c : curves) {
    if (c.points.size() < 2) continue;
    std::vector<double> radii(c.widths.size());
    std::transform(c.widths.begin(), c.widths.end(), radii.begin(),
                   [](double w) { return std::max(w * 0.5, 1e-9); });
    // Far from the world origin (a georeferenced scan) the curve is drawn relative to a
    // round origin of its own, which goes into the actor's position in double: VTK's filters
    // and buffers hold floats.
    const Vec3d origin = display_origin(c.points);
    const auto line = polyline(c.points, radii, origin);
    vtkNew<vtkPolyDataMapper> mapper;
    if (style == StrokeStyle::tube) {
      vtkNew<vtkTubeFilter> tube;
      tube->SetInputData(line);
      tube->SetNumberOfSides(10);
      tube->SetVaryRadiusToVaryRadiusByAbsoluteScalar();
      tube->CappingOn();
      mapper->SetInputConnection(tube->GetOutputPort());
    } else {
      auto ribbon = vtkSmartPointer<vtkRibbonFilter>::New();
      ribbon->SetInputData(line);
      ribbon->SetDefaultNormal(-view_direction.x, -view_direction.y, -view_direction.z);
      ribbon->UseDefaultNormalOn();
      ribbons_.push_back(ribbon);
      // The ribbon scales its width from Width (smallest scalar) to Width * WidthFactor.
      const auto [lo, hi] = std::minmax_element(radii.begin(), radii.end());
      ribbon->VaryWidthOn();
      ribbon->SetWidth(*lo);
      ribbon->SetWidthFactor(*hi / *lo);
      mapper->SetInputConnection(ribbon->GetOutputPort());
    }
    mapper->ScalarVisibilityOff();
    auto actor = vtkSmartPointer<vtkActor>::New();
    actor->SetMapper(mapper);
    actor->SetPosition(origin.x, origin.y, origin.z);
    auto* prop = actor->GetProperty();
    if (c.selected)
      prop->SetColor(1.0, 1.0, 0.3);
    else
      prop->SetColor(c.color[0], c.color[1], c.color[2]);
    prop->SetSpecular(0.3);
    renderer_->AddActor(actor);
    strokes_.push_back(actor);
  }
}

void SceneActors::set_view_direction(const Vec3d& d) {
  // Panning and zooming keep the direction (up to rounding): the ribbons need not run again.
  if (dot(d, view_direction_) > 1 - 1e-12) return;
  view_direction_ = d;
  for (auto& ribbon : ribbons_)
    ribbon->SetDefaultNormal(-d.x, -d.y, -d.z);
}

void SceneActors::set_preview(const std::vector<Vec3d>& points) {
  set_line(preview_, points);
}

void SceneActors::set_preview_tail(const std::vector<Vec3d>& points) {
  set_line(preview_tail_, points);
}

void SceneActors::set_line(vtkSmartPointer<vtkActor>& actor, const std::vector<Vec3d>& points) {
  if (actor) renderer_->RemoveActor(actor);
  actor = nullptr;
  if (points.size() < 2) return;
  vtkNew<vtkPolyDataMapper> mapper;
  const Vec3d origin = display_origin(points);
  mapper->SetInputData(polyline(points, {}, origin));
  actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->SetPosition(origin.x, origin.y, origin.z);
  actor->GetProperty()->SetColor(1.0, 0.85, 0.2);
  actor->GetProperty()->SetLineWidth(2.0);
  actor->GetProperty()->LightingOff();
  renderer_->AddActor(actor);
}

}  // namespace sketch::gui
