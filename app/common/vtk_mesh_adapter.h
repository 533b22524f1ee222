// The one place where VTK polygon data and libsketch meshes meet.
#pragma once

#include <vtkSmartPointer.h>

#include "sketch/cancel.h"
#include "sketch/mesh/mesh.h"

class vtkPolyData;

namespace sketch::app {

/// Polygons (then triangle strips) in cell order, each fan-triangulated (DESIGN.md contract).
/// Vertices, lines and empty cells are ignored. The points are read in double and recentred
/// (set_world_positions): a double-precision vtkPolyData keeps its precision. Throws
/// std::range_error for a point beyond kMaxCoordinate.
TriangleMesh to_triangle_mesh(vtkPolyData* poly);

/// The mesh as vtkPolyData with one triangle cell per mesh triangle, in order, in the mesh's
/// own frame (float positions, without its origin): place the actor at mesh.origin. `cancel`
/// (optional) is polled every 65536 points and triangles (throws sketch::Cancelled).
vtkSmartPointer<vtkPolyData> to_poly_data(const TriangleMesh& mesh,
                                          const CancelToken* cancel = nullptr);

}  // namespace sketch::app
