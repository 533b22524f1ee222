// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @class vtkSketchDocumentReader
 * @brief Reads a sketch3d document (`*.sketch.json`): its fitted curves and drawing planes.
 *
 * Output 0: the fitted curve of every stroke, one polyline per piece, evaluated at
 * SamplesPerSegment steps per cubic Bézier segment; point arrays width, pressure, arc_length,
 * surface, triangle_id, piece, stroke; cell arrays piece, stroke, label (string) and color;
 * field data label (one string per stroke), length and color (per stroke).
 * Output 1: the drawing planes as quads (bounded planes at their size, unbounded ones as a
 * square of half size PlaneSize, or sized to the curves when PlaneSize is 0), cell array plane.
 * Produced on piece 0; the other pieces (ranks) get empty polydata with the same arrays.
 */
#pragma once

#include <vtkPolyDataAlgorithm.h>

#include "SketchFiltersModule.h"

class SKETCHFILTERS_EXPORT vtkSketchDocumentReader : public vtkPolyDataAlgorithm {
 public:
  static vtkSketchDocumentReader* New();
  vtkTypeMacro(vtkSketchDocumentReader, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);
  vtkSetClampMacro(SamplesPerSegment, int, 1, 1024);
  vtkGetMacro(SamplesPerSegment, int);
  vtkSetMacro(PlaneSize, double);
  vtkGetMacro(PlaneSize, double);

  /// True for a file this reader can read (a sketch3d document).
  static int CanReadFile(const char* name);

 protected:
  vtkSketchDocumentReader();
  ~vtkSketchDocumentReader() override;
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  char* FileName = nullptr;
  int SamplesPerSegment = 16;
  double PlaneSize = 0;

 private:
  vtkSketchDocumentReader(const vtkSketchDocumentReader&) = delete;
  void operator=(const vtkSketchDocumentReader&) = delete;
};
