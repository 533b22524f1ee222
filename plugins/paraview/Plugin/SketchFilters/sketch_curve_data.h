// SPDX-License-Identifier: GPL-3.0-or-later
// The plugin's strokes and curves as VTK data: pen samples and 3D polylines read from
// polydata, projected points and fitted curves written as polydata with the arrays documented
// in docs/paraview.md. (Surfaces go through the shared adapter, adapters/vtk.)
#pragma once

#include <memory>
#include <vector>

#include "sketch/strokes/curve.h"
#include "sketch/strokes/pen_sample.h"
#include "sketch/strokes/projection.h"

class vtkDataSet;
class vtkPolyData;

namespace sketchpv {

/// Pen samples from a polyline of display coordinates: the points of its first line cell in
/// order (all points in id order when there is no line); point arrays `pressure` and `time`
/// are used when present.
std::vector<sketch::PenSample> samples_from_polyline(vtkDataSet* stroke);

/// 3D polylines: each line cell of `input` as a list of points (all points when none).
std::vector<std::vector<sketch::Vec3d>> polylines_of(vtkDataSet* input);

/// One vertex per placed sample: arrays sample, piece, surface, triangle_id, barycentric (b1,
/// b2), t, normal, pressure.
void hits_to_poly_data(const sketch::ProjectedStroke& projected,
                       const std::vector<sketch::PenSample>& samples, vtkPolyData* out);

/// Collects curves as polylines, one per piece: point arrays width, pressure, arc_length,
/// surface, triangle_id, piece, stroke; cell arrays piece, stroke. Several strokes share it.
class CurveBuilder {
 public:
  CurveBuilder();
  ~CurveBuilder();
  void add(const std::vector<std::vector<sketch::CurvePoint>>& pieces, int stroke);
  /// Moves everything collected into `out`.
  void finish(vtkPolyData* out);

 private:
  struct Arrays;
  std::unique_ptr<Arrays> a_;
};

/// Empty curve and projected-point outputs with every array of full ones: what a rank without
/// a result produces, so that appends and representations find the same arrays on every rank.
void empty_curve_outputs(vtkPolyData* curves, vtkPolyData* hits);

}  // namespace sketchpv
