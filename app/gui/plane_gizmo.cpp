// SPDX-License-Identifier: GPL-3.0-or-later
#include "plane_gizmo.h"

#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkImplicitPlaneRepresentation.h>
#include <vtkImplicitPlaneWidget2.h>
#include <vtkPlane.h>
#include <vtkProperty.h>
#include <vtkRenderWindowInteractor.h>

#include "sketch/geometry/plane_construction.h"

namespace sketch::gui {

PlaneGizmo::PlaneGizmo(vtkRenderWindowInteractor* interactor,
                       std::function<void(const DrawingPlane&, bool)> moved)
    : widget_(vtkSmartPointer<vtkImplicitPlaneWidget2>::New()), moved_(std::move(moved)) {
  vtkNew<vtkImplicitPlaneRepresentation> rep;
  rep->SetPlaceFactor(1.0);
  rep->OutlineTranslationOff();
  rep->ScaleEnabledOff();
  rep->DrawPlaneOff();  // the scene draws the plane as a grid already
  rep->GetNormalProperty()->SetColor(0.35, 0.65, 1.0);
  widget_->SetRepresentation(rep);
  widget_->SetInteractor(interactor);
  callback_->SetClientData(this);
  callback_->SetCallback([](vtkObject*, unsigned long event, void* self, void*) {
    auto* me = static_cast<PlaneGizmo*>(self);
    auto* r = static_cast<vtkImplicitPlaneRepresentation*>(me->widget_->GetRepresentation());
    double o[3], n[3];
    r->GetOrigin(o);
    r->GetNormal(n);
    DrawingPlane p = me->plane_;
    p.point = {o[0], o[1], o[2]};
    p.normal = {n[0], n[1], n[2]};
    me->moved_(p, event == vtkCommand::EndInteractionEvent);
  });
  widget_->AddObserver(vtkCommand::InteractionEvent, callback_);
  widget_->AddObserver(vtkCommand::EndInteractionEvent, callback_);
}

PlaneGizmo::~PlaneGizmo() {
  widget_->Off();
}

void PlaneGizmo::show(const DrawingPlane& plane, const WorldBounds& bounds) {
  plane_ = plane;
  auto* r = static_cast<vtkImplicitPlaneRepresentation*>(widget_->GetRepresentation());
  const WorldBounds b = plane_handle_bounds(plane, bounds);
  double box[6] = {b.lower.x, b.upper.x, b.lower.y, b.upper.y, b.lower.z, b.upper.z};
  r->PlaceWidget(box);
  r->SetOrigin(plane.point.x, plane.point.y, plane.point.z);
  r->SetNormal(plane.normal.x, plane.normal.y, plane.normal.z);
  widget_->On();
}

void PlaneGizmo::hide() {
  widget_->Off();
}

}  // namespace sketch::gui
