// What the 3D view draws: scanned meshes, drawing planes as translucent grids, strokes as tubes
// or camera-facing ribbons whose size follows pressure, and the live preview of the stroke being
// drawn.
#pragma once

#include <vtkSmartPointer.h>

#include <array>
#include <vector>

#include "sketch/bbox.h"
#include "sketch/plane.h"
#include "sketch/vec.h"

class vtkActor;
class vtkPolyData;
class vtkRenderer;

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

  void add_mesh(vtkPolyData* surface);
  void clear_meshes();
  /// Grid size used for unbounded planes.
  void set_planes(const std::vector<DrawingPlane>& planes, int active, const BBox& scene_bounds);
  void set_strokes(const std::vector<DisplayCurve>& curves, StrokeStyle style,
                   const Vec3d& view_direction);
  /// The stroke being drawn, as a thin polyline; empty clears it.
  void set_preview(const std::vector<Vec3d>& points);

 private:
  vtkRenderer* renderer_;
  std::vector<vtkSmartPointer<vtkActor>> meshes_, planes_, strokes_;
  vtkSmartPointer<vtkActor> preview_;
};

/// A polyline (one line cell) with a "width" point array when widths are given.
vtkSmartPointer<vtkPolyData> polyline(const std::vector<Vec3d>& points,
                                      const std::vector<double>& widths = {});

}  // namespace sketch::gui
