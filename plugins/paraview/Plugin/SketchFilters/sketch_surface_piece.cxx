// SPDX-License-Identifier: GPL-3.0-or-later
#include "sketch_surface_piece.h"

#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkDataSet.h>
#include <vtkDataSetSurfaceFilter.h>
#include <vtkNew.h>
#include <vtkPolyData.h>

#include <algorithm>
#include <array>
#include <numeric>
#include <stdexcept>

#include "sketch_vtk/mesh_adapter.h"

namespace sketchpv {
namespace {

/// Sorts the triangles of `piece` by global id (stable), keeping each triangle's vertex order.
void sort_by_global_id(SurfacePiece& piece) {
  std::vector<std::size_t> order(piece.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return piece.global_ids[a] < piece.global_ids[b];
  });
  std::vector<std::array<std::uint32_t, 3>> triangles(order.size());
  std::vector<std::int64_t> ids(order.size());
  for (std::size_t i = 0; i < order.size(); ++i) {
    triangles[i] = piece.mesh->triangles[order[i]];
    ids[i] = piece.global_ids[order[i]];
  }
  piece.mesh->triangles = std::move(triangles);
  piece.global_ids = std::move(ids);
}

}  // namespace

vtkPolyData* surface_of(vtkDataObject* input, vtkPolyData* scratch) {
  if (auto* poly = vtkPolyData::SafeDownCast(input)) return poly;
  auto* data = vtkDataSet::SafeDownCast(input);
  if (!data) {
    if (input) throw std::runtime_error("the surface must be a dataset (merge blocks first)");
    return nullptr;
  }
  vtkNew<vtkDataSetSurfaceFilter> surface;
  surface->SetInputData(data);
  surface->Update();
  scratch->ShallowCopy(surface->GetOutput());
  return scratch;
}

SurfacePiece surface_piece(vtkDataObject* input, bool* has_global_ids) {
  vtkNew<vtkPolyData> scratch;
  vtkPolyData* poly = surface_of(input, scratch);
  SurfacePiece piece;
  if (has_global_ids) *has_global_ids = false;
  if (!poly || !poly->GetPoints()) return piece;
  std::vector<vtkIdType> cells;
  *piece.mesh = sketch_vtk::to_triangle_mesh(poly, &cells);
  vtkDataArray* first = poly->GetCellData()->GetArray(kFirstTriangleArray);
  if (has_global_ids) *has_global_ids = first != nullptr;
  piece.global_ids.resize(cells.size());
  std::int64_t in_cell = 0;  // the triangle's place in its cell's fan
  for (std::size_t k = 0; k < cells.size(); ++k) {
    in_cell = k > 0 && cells[k - 1] == cells[k] ? in_cell + 1 : 0;
    piece.global_ids[k] = first ? static_cast<std::int64_t>(first->GetTuple1(cells[k])) + in_cell
                                : static_cast<std::int64_t>(k);
  }
  if (first) sort_by_global_id(piece);
  return piece;
}

void to_global_ids(sketch::ProjectedStroke& projected, const SurfacePiece& piece) {
  for (auto& h : projected.points)
    if (h && h->triangle >= 0 && static_cast<std::size_t>(h->triangle) < piece.size())
      h->triangle = piece.global_ids[static_cast<std::size_t>(h->triangle)];
}

}  // namespace sketchpv
