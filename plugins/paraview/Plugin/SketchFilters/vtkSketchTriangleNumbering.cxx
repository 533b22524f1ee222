// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkSketchTriangleNumbering.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCellType.h>
#include <vtkDataSet.h>
#include <vtkIdList.h>
#include <vtkIdTypeArray.h>
#include <vtkInformation.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <vector>

#include "sketch_parallel.h"
#include "sketch_surface_piece.h"
#include "sketch_vtk/mesh_adapter.h"

vtkStandardNewMacro(vtkSketchTriangleNumbering);

namespace {

/// Triangles of each cell, in cell order, as the adapter (and sketch3d-cli) count them.
std::vector<std::int64_t> triangles_per_cell(vtkDataSet* data) {
  std::vector<std::int64_t> counts(static_cast<std::size_t>(data->GetNumberOfCells()), 0);
  if (auto* poly = vtkPolyData::SafeDownCast(data)) {
    vtkIdType cell = poly->GetNumberOfVerts() + poly->GetNumberOfLines();
    for (vtkCellArray* cells : {poly->GetPolys(), poly->GetStrips()})
      sketch_vtk::for_each_cell(cells, [&](vtkIdType n, const vtkIdType*) {
        counts[static_cast<std::size_t>(cell++)] = sketch_vtk::fan_triangles(n);
      });
    return counts;
  }
  vtkNew<vtkIdList> points;
  for (vtkIdType c = 0; c < data->GetNumberOfCells(); ++c) {
    const int type = data->GetCellType(c);
    if (type == VTK_TRIANGLE || type == VTK_QUAD || type == VTK_POLYGON ||
        type == VTK_TRIANGLE_STRIP) {
      data->GetCellPoints(c, points);
      counts[static_cast<std::size_t>(c)] = sketch_vtk::fan_triangles(points->GetNumberOfIds());
    }
  }
  return counts;
}

}  // namespace

int vtkSketchTriangleNumbering::FillInputPortInformation(int, vtkInformation* info) {
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkDataSet");
  return 1;
}

int vtkSketchTriangleNumbering::RequestData(vtkInformation*, vtkInformationVector** in,
                                            vtkInformationVector* out) {
  vtkDataSet* input = vtkDataSet::GetData(in[0], 0);
  vtkDataSet* output = vtkDataSet::GetData(out, 0);
  if (!input || !output) return 0;
  output->ShallowCopy(input);
  const std::vector<std::int64_t> counts = triangles_per_cell(input);
  std::int64_t total = 0;
  for (const std::int64_t c : counts)
    total += c;
  std::int64_t next = sketchpv::exclusive_offset(sketchpv::parallel_controller(), total);
  vtkNew<vtkIdTypeArray> first;
  first->SetName(sketchpv::kFirstTriangleArray);
  first->SetNumberOfTuples(static_cast<vtkIdType>(counts.size()));
  for (std::size_t c = 0; c < counts.size(); ++c) {
    first->SetValue(static_cast<vtkIdType>(c), counts[c] > 0 ? next : -1);
    next += counts[c];
  }
  output->GetCellData()->AddArray(first);
  return 1;
}

void vtkSketchTriangleNumbering::PrintSelf(ostream& os, vtkIndent indent) {
  this->Superclass::PrintSelf(os, indent);
}
