// SPDX-License-Identifier: GPL-3.0-or-later
// The view's camera: right-drag rotates about the focal point, middle-drag pans, the wheel
// zooms; presets and "reset view". The maths of each move is libsketch's
// (sketch/camera/camera_moves.h); this adapter reads the VTK camera into the camera contract and
// writes the moved camera back.
#pragma once

#include "sketch/camera/camera.h"
#include "sketch/camera/camera_moves.h"
#include "sketch/geometry/bbox.h"

class vtkCamera;
class vtkRenderer;

namespace sketch::gui {

using ViewPreset = sketch::StandardView;

class CameraController {
 public:
  explicit CameraController(vtkRenderer* renderer) : renderer_(renderer) {}

  /// Trackball rotation about the focal point by a drag of (dx, dy) display pixels (orbit).
  void rotate(double dx, double dy);
  /// Moves the camera so the point under the cursor follows a drag of (dx, dy) pixels.
  void pan(double dx, double dy, double viewport_height);
  /// factor > 1 moves closer (or shrinks the parallel scale).
  void zoom(double factor);
  /// Frames `bounds` looking from the current direction (with no bounds, VTK frames what the
  /// renderer shows).
  void reset(const WorldBounds& bounds);
  /// Looks at `bounds` from a standard direction (+y up, front looks down -z).
  void preset(ViewPreset view, const WorldBounds& bounds);

  /// The camera contract's view of the renderer's camera for a viewport of w x h pixels.
  Camera to_sketch(double viewport_width, double viewport_height) const;
  /// Sets the renderer's camera from the contract (viewport size is the window's own).
  void apply(const Camera& camera);

 private:
  vtkCamera* camera() const;
  /// to_sketch() for the renderer's own size in pixels.
  Camera current() const;
  void fit_clipping_range();
  vtkRenderer* renderer_;
};

}  // namespace sketch::gui
