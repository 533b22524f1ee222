// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @class vtkSketchCurveOnSurface
 * @brief Projects existing 3D polylines onto a surface and fits curves on it.
 *
 * Input 0 is the surface (any dataset, triangulated as vtkSketchStrokeProjection does), input 1
 * the polylines (each line cell; all points in order when there are none). Each point moves to
 * the nearest surface point (Mode 0, a BVH closest-point query) or along Direction (Mode 1: the
 * closest hit of the ray from the point, and with BothWays of the opposite ray too, whichever
 * is nearer). Points farther than MaxDistance (when positive) or that hit nothing split the
 * line. Each piece is resampled (Spacing), smoothed and fitted with cubic Béziers within
 * Tolerance (world units; 0 picks 1/1000 of the polylines' diagonal, Spacing 0 four times the
 * tolerance).
 *
 * Output 0: the fitted curves (arrays as vtkSketchStrokeProjection's, `stroke` = polyline
 * index); output 1: the projected points (sample = point index over all polylines, t = the
 * distance moved, triangle_id, barycentric). Under MPI the ranks' answers are gathered as in
 * vtkSketchStrokeProjection and equal the serial ones; the output is on rank 0, and the other
 * ranks' outputs are empty polydata with the same arrays.
 *
 * SmoothingPasses and CornerAngle start at libsketch's StrokeSettings defaults. The surface's
 * mesh and BVH are kept between executions and built again only when the surface input changes
 * (SurfaceBuilds counts the builds).
 */
#pragma once

#include <vtkPolyDataAlgorithm.h>

#include "SketchFiltersModule.h"

class SKETCHFILTERS_EXPORT vtkSketchCurveOnSurface : public vtkPolyDataAlgorithm {
 public:
  static vtkSketchCurveOnSurface* New();
  vtkTypeMacro(vtkSketchCurveOnSurface, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum { NEAREST = 0, DIRECTION = 1 };
  vtkSetClampMacro(Mode, int, 0, 1);
  vtkGetMacro(Mode, int);
  vtkSetVector3Macro(Direction, double);
  vtkGetVector3Macro(Direction, double);
  vtkSetMacro(BothWays, vtkTypeBool);
  vtkGetMacro(BothWays, vtkTypeBool);
  vtkSetMacro(MaxDistance, double);
  vtkGetMacro(MaxDistance, double);
  vtkSetMacro(Tolerance, double);
  vtkGetMacro(Tolerance, double);
  vtkSetMacro(Spacing, double);
  vtkGetMacro(Spacing, double);
  vtkSetMacro(SmoothingPasses, int);
  vtkGetMacro(SmoothingPasses, int);
  vtkSetMacro(CornerAngle, double);
  vtkGetMacro(CornerAngle, double);
  vtkSetClampMacro(SamplesPerSegment, int, 1, 1024);
  vtkGetMacro(SamplesPerSegment, int);

  /// How many times this rank converted the surface input and built its BVH.
  int GetSurfaceBuilds();

 protected:
  vtkSketchCurveOnSurface();
  ~vtkSketchCurveOnSurface() override;
  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int Mode = NEAREST;
  double Direction[3] = {0, 0, -1};
  vtkTypeBool BothWays = 1;
  double MaxDistance = 0;
  double Tolerance = 0;
  double Spacing = 0;
  // The constructor sets these from sketch::StrokeSettings and sketch::ExportOptions.
  int SmoothingPasses;
  double CornerAngle;
  int SamplesPerSegment;

 private:
  struct vtkInternals;
  vtkInternals* Internals;
  vtkSketchCurveOnSurface(const vtkSketchCurveOnSurface&) = delete;
  void operator=(const vtkSketchCurveOnSurface&) = delete;
};
