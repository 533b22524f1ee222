// SPDX-License-Identifier: GPL-3.0-or-later
// The one place where VTK polygon data and libsketch meshes meet, shared by the app (system
// VTK) and the ParaView plugin (ParaView's VTK): adapters/vtk/CMakeLists.txt builds it against
// whichever VTK its caller found.
#pragma once

#include <vtkCellArray.h>
#include <vtkCellArrayIterator.h>
#include <vtkSmartPointer.h>
#include <vtkType.h>

#include <cstdint>
#include <vector>

#include "sketch/cancel.h"
#include "sketch/mesh/mesh.h"

class vtkPolyData;

namespace sketch_vtk {

/// Calls fn(n, ids) for each cell of `cells`, in order (nothing when `cells` is null).
template <typename Fn>
void for_each_cell(vtkCellArray* cells, Fn&& fn) {
  if (!cells) return;
  auto it = vtk::TakeSmartPointer(cells->NewIterator());
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell()) {
    vtkIdType n;
    const vtkIdType* pts;
    it->GetCurrentCell(n, pts);
    fn(n, pts);
  }
}

/// Number of triangles a polygon or triangle strip of `size` points gives.
inline std::int64_t fan_triangles(std::int64_t size) {
  return size >= 3 ? size - 2 : 0;
}

/// Polygons (then triangle strips) in cell order, each fan-triangulated (DESIGN.md contract).
/// Vertices, lines and empty cells are ignored. The points are read in double and recentred
/// (set_world_positions): a double-precision vtkPolyData keeps its precision. With
/// `triangle_cells`, it receives the polydata cell id of every triangle (cell ids count verts,
/// lines, polys, then strips, as vtkPolyData does). Throws std::range_error for a point beyond
/// kMaxCoordinate.
sketch::TriangleMesh to_triangle_mesh(vtkPolyData* poly,
                                      std::vector<vtkIdType>* triangle_cells = nullptr);

/// The mesh as vtkPolyData with one triangle cell per mesh triangle, in order, in the mesh's
/// own frame (float positions, without its origin): place the actor at mesh.origin. `cancel`
/// (optional) is polled every 65536 points and triangles (throws sketch::Cancelled).
vtkSmartPointer<vtkPolyData> to_poly_data(const sketch::TriangleMesh& mesh,
                                          const sketch::CancelToken* cancel = nullptr);

}  // namespace sketch_vtk
