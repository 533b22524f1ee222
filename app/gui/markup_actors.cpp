// SPDX-License-Identifier: GPL-3.0-or-later
#include "markup_actors.h"

#include <vtkActor.h>
#include <vtkBillboardTextActor3D.h>
#include <vtkGlyph3D.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkSphereSource.h>
#include <vtkTextProperty.h>

#include "scene_actors.h"
#include "session.h"
#include "sketch_view.h"

namespace sketch::gui {
namespace {

Color markup_color(const Document& document, const Markup& m) {
  if (const Category* c = document.category(m.info.category)) return c->color;
  return m.color;
}

/// Spheres of `radius` at `points` (relative to `origin`), one glyph each.
vtkSmartPointer<vtkActor> spheres(const std::vector<Vec3d>& points, const Vec3d& origin,
                                  double radius) {
  vtkNew<vtkPoints> pts;
  pts->SetDataTypeToDouble();
  for (const Vec3d& p : points)
    pts->InsertNextPoint(p.x - origin.x, p.y - origin.y, p.z - origin.z);
  vtkNew<vtkPolyData> centres;
  centres->SetPoints(pts);
  vtkNew<vtkSphereSource> sphere;
  sphere->SetRadius(radius);
  sphere->SetThetaResolution(16);
  sphere->SetPhiResolution(12);
  vtkNew<vtkGlyph3D> glyphs;
  glyphs->SetInputData(centres);
  glyphs->SetSourceConnection(sphere->GetOutputPort());
  glyphs->ScalingOff();
  glyphs->OrientOff();
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(glyphs->GetOutputPort());
  mapper->ScalarVisibilityOff();
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->SetPosition(origin.x, origin.y, origin.z);
  actor->PickableOff();
  actor->GetProperty()->SetSpecular(0.4);
  return actor;
}

}  // namespace

MarkupActors::MarkupActors(Session& session, SketchView& view, QObject* parent)
    : QObject(parent), session_(session), view_(view), renderer_(view.renderer()) {
  setObjectName("markup_actors");
  connect(&session_, &Session::strokes_changed, this, &MarkupActors::refresh);
  connect(&session_, &Session::meshes_changed, this, &MarkupActors::refresh);
  refresh();
}

MarkupActors::~MarkupActors() {
  clear();
}

void MarkupActors::clear() {
  for (auto& a : actors_)
    renderer_->RemoveActor(a);
  for (auto& l : labels_)
    renderer_->RemoveActor(l);
  actors_.clear();
  labels_.clear();
  label_texts_.clear();
  spheres_ = polylines_ = 0;
}

void MarkupActors::refresh() {
  clear();
  const Document& doc = session_.document();
  const WorldBounds bounds = session_.bounds();
  const double size = bounds.empty() ? 1.0 : length(bounds.diagonal());
  const double radius = 0.008 * size;
  for (const Markup& m : doc.markups) {
    if (!doc.shown(m.info)) continue;  // its category is hidden
    std::vector<Vec3d> placed;
    for (const ControlPoint& p : m.points)
      if (p.position) placed.push_back(p.position->point);
    if (placed.empty()) continue;
    const Color c = markup_color(doc, m);
    const Vec3d origin = display_origin(placed);
    const bool landmarks = m.kind == MarkupKind::landmarks;
    auto glyphs = spheres(placed, origin, landmarks ? radius : 0.6 * radius);
    glyphs->GetProperty()->SetColor(c.r, c.g, c.b);
    renderer_->AddActor(glyphs);
    actors_.push_back(glyphs);
    spheres_ += placed.size();
    if (!landmarks && placed.size() >= 2) {
      vtkNew<vtkPolyDataMapper> mapper;
      mapper->SetInputData(polyline(placed, {}, origin));
      auto line = vtkSmartPointer<vtkActor>::New();
      line->SetMapper(mapper);
      line->SetPosition(origin.x, origin.y, origin.z);
      line->PickableOff();
      auto* prop = line->GetProperty();
      prop->SetColor(c.r, c.g, c.b);
      prop->SetLineWidth(3.0);
      prop->LightingOff();
      renderer_->AddActor(line);
      actors_.push_back(line);
      ++polylines_;
    }
    if (!landmarks) continue;
    // The names, beside their spheres, always facing the viewer.
    for (const ControlPoint& p : m.points) {
      if (!p.position) continue;
      const std::string text = p.name.empty() ? m.info.label : p.name;
      if (text.empty()) continue;
      auto label = vtkSmartPointer<vtkBillboardTextActor3D>::New();
      label->SetInput(text.c_str());
      const Vec3d at = p.position->point + p.position->normal * (1.5 * radius);
      label->SetPosition(at.x, at.y, at.z);
      label->SetDisplayOffset(8, 4);
      label->PickableOff();
      vtkTextProperty* tp = label->GetTextProperty();
      tp->SetFontSize(15);
      tp->SetColor(1.0, 1.0, 1.0);
      tp->BoldOn();
      tp->SetBackgroundColor(0.1, 0.1, 0.12);
      tp->SetBackgroundOpacity(0.55);
      tp->SetFrame(false);
      renderer_->AddActor(label);
      labels_.push_back(label);
      label_texts_.push_back(text);
    }
  }
  view_.request_render();
}

}  // namespace sketch::gui
