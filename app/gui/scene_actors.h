// SPDX-License-Identifier: GPL-3.0-or-later
// What the 3D view draws: scanned meshes, drawing planes as translucent grids, strokes as tubes
// or camera-facing ribbons whose size follows pressure, and the live preview of the stroke being
// drawn.
#pragma once

#include <vtkSmartPointer.h>

#include <array>
#include <vector>

#include "sketch/geometry/affine_transform.h"
#include "sketch/geometry/bbox.h"
#include "sketch/geometry/plane.h"
#include "sketch/geometry/vec.h"
#include "sketch/mesh/mesh.h"

class vtkActor;
class vtkPolyData;
class vtkRenderer;
class vtkRibbonFilter;

namespace sketch::gui {

enum class StrokeStyle { tube, ribbon };

/// A curve sampled for display: points with a full width (world units) at each.
struct DisplayCurve {
  std::vector<Vec3d> points;
  std::vector<double> widths;
  std::array<double, 3> color{0.95, 0.45, 0.1};
  bool selected = false;
};

class SceneActors {
 public:
  explicit SceneActors(vtkRenderer* renderer);
  ~SceneActors();

  /// A mesh in its own frame, drawn where `placement` (Scene::placement) puts it: the
  /// origin of a georeferenced scan goes into the actor's matrix (double), not its points.
  void add_mesh(vtkPolyData* surface, const AffineTransform& placement);
  void clear_meshes();
  /// Grid size used for unbounded planes.
  void set_planes(const std::vector<DrawingPlane>& planes, int active,
                  const WorldBounds& scene_bounds);
  void set_strokes(const std::vector<DisplayCurve>& curves, StrokeStyle style,
                   const Vec3d& view_direction);
  /// Turns the ribbons (if that is the style) to face a new view direction. Cheap: only the
  /// ribbon filters run again, at the next render; the curves are not evaluated again.
  void set_view_direction(const Vec3d& view_direction);
  /// The stroke being drawn, as a thin polyline in two parts: the part that changes rarely and
  /// its end, which changes with every sample (they share their joining point); empty clears.
  void set_preview(const std::vector<Vec3d>& points);
  void set_preview_tail(const std::vector<Vec3d>& points);

 private:
  vtkRenderer* renderer_;
  std::vector<vtkSmartPointer<vtkActor>> meshes_, planes_, strokes_;
  std::vector<vtkSmartPointer<vtkRibbonFilter>> ribbons_;  ///< of strokes_, in ribbon style
  Vec3d view_direction_;                                   ///< the ribbons face -this
  void set_line(vtkSmartPointer<vtkActor>& actor, const std::vector<Vec3d>& points);
  vtkSmartPointer<vtkActor> preview_, preview_tail_;
};

/// A polyline (one line cell) with a "width" point array when widths are given, its points
/// taken relative to `origin` (the actor is placed there).
vtkSmartPointer<vtkPolyData> polyline(const std::vector<Vec3d>& points,
                                      const std::vector<double>& widths = {},
                                      const Vec3d& origin = {});
/// Where to draw these points from: (0, 0, 0) near the world origin, else a round point near
/// them (choose_origin), so the floats VTK draws with lose nothing.
Vec3d display_origin(const std::vector<Vec3d>& points);

}  // namespace sketch::gui
