// SPDX-License-Identifier: GPL-3.0-or-later
// The 3D handle that moves and rotates the active drawing plane in Plane mode
// (vtkImplicitPlaneWidget2): drag the plane to move it along its normal, drag the arrow to tilt.
#pragma once

#include <vtkNew.h>
#include <vtkSmartPointer.h>

#include <functional>

#include "sketch/geometry/bbox.h"
#include "sketch/geometry/plane.h"

class vtkImplicitPlaneWidget2;
class vtkRenderWindowInteractor;
class vtkCallbackCommand;

namespace sketch::gui {

class PlaneGizmo {
 public:
  /// `moved(plane, finished)` is called while dragging and once more when the drag ends.
  PlaneGizmo(vtkRenderWindowInteractor* interactor,
             std::function<void(const DrawingPlane&, bool finished)> moved);
  ~PlaneGizmo();

  void show(const DrawingPlane& plane, const WorldBounds& bounds);
  void hide();

 private:
  vtkSmartPointer<vtkImplicitPlaneWidget2> widget_;
  vtkNew<vtkCallbackCommand> callback_;
  std::function<void(const DrawingPlane&, bool)> moved_;
  DrawingPlane plane_;
};

}  // namespace sketch::gui
