// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @class vtkSketchStrokeProjection
 * @brief Projects a pen stroke (display coordinates) onto a surface and fits a 3D curve.
 *
 * Input 0 is the surface (any dataset: its surface is extracted and fan-triangulated in cell
 * order, so triangle ids are those of `sketch3d-cli`). Input 1 (optional) is the stroke: a
 * polyline whose point x, y are display coordinates, with optional point arrays `pressure` and
 * `time`; StrokeFileName (a CSV `x,y,pressure,time`) replaces it when set. The camera follows
 * the DESIGN.md contract (vtkCamera parameters and the viewport size); CameraFileName (a
 * camera.json) replaces the camera properties when set.
 *
 * Output 0 is the fitted curve (one polyline per piece), output 1 the projected points (one
 * vertex per placed sample, with triangle_id and barycentric). Under MPI each rank casts
 * against its piece, the ranks' hit triangles are gathered and the stroke is projected again on
 * them (sketch_parallel.h): the result equals the serial one exactly. It is produced on rank 0;
 * the other ranks' outputs are empty polydata with the same arrays and field data.
 *
 * The fitting properties start at libsketch's StrokeSettings defaults. The surface's mesh and
 * BVH are kept between executions and built again only when the surface input changes
 * (SurfaceBuilds counts the builds).
 */
#pragma once

#include <vtkPolyDataAlgorithm.h>

#include "SketchFiltersModule.h"

class SKETCHFILTERS_EXPORT vtkSketchStrokeProjection : public vtkPolyDataAlgorithm {
 public:
  static vtkSketchStrokeProjection* New();
  vtkTypeMacro(vtkSketchStrokeProjection, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  vtkSetVector3Macro(CameraPosition, double);
  vtkGetVector3Macro(CameraPosition, double);
  vtkSetVector3Macro(CameraFocalPoint, double);
  vtkGetVector3Macro(CameraFocalPoint, double);
  vtkSetVector3Macro(CameraViewUp, double);
  vtkGetVector3Macro(CameraViewUp, double);
  vtkSetMacro(CameraViewAngle, double);
  vtkGetMacro(CameraViewAngle, double);
  vtkSetMacro(CameraParallelProjection, vtkTypeBool);
  vtkGetMacro(CameraParallelProjection, vtkTypeBool);
  vtkSetMacro(CameraParallelScale, double);
  vtkGetMacro(CameraParallelScale, double);
  vtkSetVector2Macro(ViewportSize, double);
  vtkGetVector2Macro(ViewportSize, double);
  vtkSetStringMacro(CameraFileName);
  vtkGetStringMacro(CameraFileName);
  vtkSetStringMacro(StrokeFileName);
  vtkGetStringMacro(StrokeFileName);

  /// 0 meshes, 1 first-hit-depth (StrokeSettings::placement).
  vtkSetClampMacro(Placement, int, 0, 1);
  vtkGetMacro(Placement, int);
  /// 0 split, 1 plane (StrokeSettings::on_miss).
  vtkSetClampMacro(OnMiss, int, 0, 1);
  vtkGetMacro(OnMiss, int);
  vtkSetMacro(TolerancePx, double);
  vtkGetMacro(TolerancePx, double);
  vtkSetMacro(SpacingPx, double);
  vtkGetMacro(SpacingPx, double);
  vtkSetMacro(SmoothingPasses, int);
  vtkGetMacro(SmoothingPasses, int);
  vtkSetMacro(CornerAngle, double);
  vtkGetMacro(CornerAngle, double);
  vtkSetMacro(DepthJumpPx, double);
  vtkGetMacro(DepthJumpPx, double);
  vtkSetMacro(WidthPx, double);
  vtkGetMacro(WidthPx, double);
  vtkSetClampMacro(SamplesPerSegment, int, 1, 1024);
  vtkGetMacro(SamplesPerSegment, int);

  /// How many times this rank converted the surface input and built its BVH.
  int GetSurfaceBuilds();

 protected:
  vtkSketchStrokeProjection();
  ~vtkSketchStrokeProjection() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double CameraPosition[3] = {0, 0, 1};
  double CameraFocalPoint[3] = {0, 0, 0};
  double CameraViewUp[3] = {0, 1, 0};
  double CameraViewAngle = 30;
  vtkTypeBool CameraParallelProjection = 0;
  double CameraParallelScale = 1;
  double ViewportSize[2] = {300, 300};
  char* CameraFileName = nullptr;
  char* StrokeFileName = nullptr;
  // The constructor sets these from sketch::StrokeSettings and sketch::ExportOptions.
  int Placement;
  int OnMiss;
  double TolerancePx;
  double SpacingPx;
  int SmoothingPasses;
  double CornerAngle;
  double DepthJumpPx;
  double WidthPx;
  int SamplesPerSegment;

 private:
  struct vtkInternals;
  vtkInternals* Internals;
  vtkSketchStrokeProjection(const vtkSketchStrokeProjection&) = delete;
  void operator=(const vtkSketchStrokeProjection&) = delete;
};
