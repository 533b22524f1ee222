// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @class vtkSketchTriangleNumbering
 * @brief Records the sketch3d triangle numbering of a surface as a cell array.
 *
 * Adds the cell array `sketch_first_triangle`: the global id of the first triangle of each
 * cell's fan (polygons fan-triangulated in cell order, then strips, as `sketch3d-cli` numbers a
 * mesh file), -1 for cells without triangles. Apply it before redistributing a surface across
 * ranks (RedistributeDataSet, D3): the projection filters then report the triangle ids of the
 * whole mesh on every rank. When the input is already in pieces, the pieces are numbered in
 * rank order.
 */
#pragma once

#include <vtkPassInputTypeAlgorithm.h>

#include "SketchFiltersModule.h"

class SKETCHFILTERS_EXPORT vtkSketchTriangleNumbering : public vtkPassInputTypeAlgorithm {
 public:
  static vtkSketchTriangleNumbering* New();
  vtkTypeMacro(vtkSketchTriangleNumbering, vtkPassInputTypeAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

 protected:
  vtkSketchTriangleNumbering() = default;
  ~vtkSketchTriangleNumbering() override = default;
  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

 private:
  vtkSketchTriangleNumbering(const vtkSketchTriangleNumbering&) = delete;
  void operator=(const vtkSketchTriangleNumbering&) = delete;
};
