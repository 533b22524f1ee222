// Moving the view's camera the way sketch3d's users expect: right-drag rotates about the focal
// point, middle-drag pans, the wheel zooms; presets and "reset view". Also the conversion of the
// VTK camera into libsketch's camera contract.
#pragma once

#include "sketch/geometry/bbox.h"
#include "sketch/camera/camera.h"

class vtkCamera;
class vtkRenderer;

namespace sketch::gui {

enum class ViewPreset { front, back, left, right, top, bottom };

class CameraController {
 public:
  explicit CameraController(vtkRenderer* renderer) : renderer_(renderer) {}

  /// Trackball rotation about the focal point by a drag of (dx, dy) display pixels.
  void rotate(double dx, double dy);
  /// Moves the camera so the point under the cursor follows a drag of (dx, dy) pixels.
  void pan(double dx, double dy, double viewport_height);
  /// factor > 1 moves closer (or shrinks the parallel scale).
  void zoom(double factor);
  /// Frames `bounds` looking from the current direction.
  void reset(const WorldBounds& bounds);
  /// Looks at `bounds` from a standard direction (+y up, front looks down -z).
  void preset(ViewPreset view, const WorldBounds& bounds);

  /// The camera contract's view of the renderer's camera for a viewport of w x h pixels.
  Camera to_sketch(double viewport_width, double viewport_height) const;
  /// Sets the renderer's camera from the contract (viewport size is the window's own).
  void apply(const Camera& camera);

 private:
  vtkCamera* camera() const;
  void fit_clipping_range();
  vtkRenderer* renderer_;
};

}  // namespace sketch::gui
