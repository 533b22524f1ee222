// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkSketchStrokeProjection.h"

#include <vtkDataSet.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkMultiProcessController.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPolyData.h>
#include <vtkStreamingDemandDrivenPipeline.h>

#include <algorithm>
#include <exception>
#include <optional>
#include <vector>

#include "sketch/camera/camera_json.h"
#include "sketch/document/exports.h"
#include "sketch/strokes/active_plane.h"
#include "sketch/strokes/drawn_stroke.h"
#include "sketch/strokes/scene.h"
#include "sketch/strokes/stroke_csv.h"
#include "sketch_curve_data.h"
#include "sketch_parallel.h"
#include "sketch_surface_cache.h"

vtkStandardNewMacro(vtkSketchStrokeProjection);

struct vtkSketchStrokeProjection::vtkInternals {
  sketchpv::SurfaceCache surface;
};

namespace {

void add_scalar(vtkFieldData* fd, const char* name, double value) {
  vtkNew<vtkDoubleArray> a;
  a->SetName(name);
  a->InsertNextValue(value);
  fd->AddArray(a);
}

}  // namespace

vtkSketchStrokeProjection::vtkSketchStrokeProjection() : Internals(new vtkInternals) {
  this->SetNumberOfInputPorts(2);
  this->SetNumberOfOutputPorts(2);
  // libsketch's defaults (Sketch.xml's default_values are generated from the same ones).
  const sketch::StrokeSettings defaults;
  this->Placement = defaults.placement == sketch::Placement::first_hit_depth ? 1 : 0;
  this->OnMiss = defaults.on_miss == sketch::OnMiss::plane ? 1 : 0;
  this->TolerancePx = defaults.tolerance_px;
  this->SpacingPx = defaults.spacing_px;
  this->SmoothingPasses = defaults.smoothing_passes;
  this->CornerAngle = defaults.corner_angle_deg;
  this->DepthJumpPx = defaults.depth_jump_px;
  this->WidthPx = defaults.width_px;
  this->SamplesPerSegment = sketch::ExportOptions{}.points_per_segment;
}

vtkSketchStrokeProjection::~vtkSketchStrokeProjection() {
  this->SetCameraFileName(nullptr);
  this->SetStrokeFileName(nullptr);
  delete this->Internals;
}

int vtkSketchStrokeProjection::GetSurfaceBuilds() {
  return this->Internals->surface.builds();
}

int vtkSketchStrokeProjection::FillInputPortInformation(int port, vtkInformation* info) {
  if (port == 0) {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkDataSet");
  } else {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkDataSet");
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  }
  return 1;
}

int vtkSketchStrokeProjection::RequestUpdateExtent(vtkInformation*, vtkInformationVector** in,
                                                   vtkInformationVector*) {
  // The surface comes in pieces (the default request); every rank needs the whole stroke.
  if (in[1]->GetNumberOfInformationObjects() > 0) {
    vtkInformation* info = in[1]->GetInformationObject(0);
    info->Set(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER(), 0);
    info->Set(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES(), 1);
  }
  return 1;
}

int vtkSketchStrokeProjection::RequestData(vtkInformation*, vtkInformationVector** in,
                                           vtkInformationVector* out) {
  vtkDataObject* surface = vtkDataObject::GetData(in[0], 0);
  vtkDataSet* stroke_input =
      in[1]->GetNumberOfInformationObjects() > 0 ? vtkDataSet::GetData(in[1], 0) : nullptr;
  vtkPolyData* curve_out = vtkPolyData::GetData(out, 0);
  vtkPolyData* hits_out = vtkPolyData::GetData(out, 1);
  vtkMultiProcessController* controller = sketchpv::parallel_controller();

  sketch::Stroke stroke;
  try {
    if (this->CameraFileName && *this->CameraFileName) {
      stroke.camera = sketch::read_camera_file(this->CameraFileName);
    } else {
      sketch::Camera& c = stroke.camera;
      c.position = {this->CameraPosition[0], this->CameraPosition[1], this->CameraPosition[2]};
      c.focal_point = {this->CameraFocalPoint[0], this->CameraFocalPoint[1],
                       this->CameraFocalPoint[2]};
      c.view_up = {this->CameraViewUp[0], this->CameraViewUp[1], this->CameraViewUp[2]};
      c.view_angle = this->CameraViewAngle;
      c.parallel_projection = this->CameraParallelProjection != 0;
      c.parallel_scale = this->CameraParallelScale;
      c.viewport_width = this->ViewportSize[0];
      c.viewport_height = this->ViewportSize[1];
      c.validate();
    }
    sketch::StrokeSettings& s = stroke.settings;
    s.placement =
        this->Placement == 1 ? sketch::Placement::first_hit_depth : sketch::Placement::meshes;
    s.on_miss = this->OnMiss == 1 ? sketch::OnMiss::plane : sketch::OnMiss::split;
    s.tolerance_px = this->TolerancePx;
    s.spacing_px = this->SpacingPx;
    s.smoothing_passes = this->SmoothingPasses;
    s.corner_angle_deg = this->CornerAngle;
    s.depth_jump_px = this->DepthJumpPx;
    s.width_px = this->WidthPx;
    if (this->StrokeFileName && *this->StrokeFileName)
      stroke.samples = sketch::read_stroke_csv_file(this->StrokeFileName);
    else
      stroke.samples = sketchpv::samples_from_polyline(stroke_input);
  } catch (const std::exception& e) {
    // Every rank sees the same properties and files, so every rank stops here together.
    vtkErrorMacro(<< e.what());
    return 0;
  }

  static const sketchpv::CachedSurface no_surface;
  const sketchpv::CachedSurface* cached = &no_surface;
  try {
    cached = &this->Internals->surface.get(surface);
  } catch (const std::exception& e) {
    // Go on with no triangles: the other ranks wait for this one in query_piece.
    vtkErrorMacro(<< e.what());
  }
  const sketch::CameraRays camera(stroke.camera);
  // Each rank's closest hit of every sample ray: the candidates.
  const sketchpv::QueryPiece query =
      sketchpv::query_piece(controller, *cached, [&](const sketch::Scene& own) {
        std::vector<sketch::RayD> rays;
        for (const sketch::PenSample& p : stroke.samples)
          rays.push_back(camera.ray(p.x, p.y));
        std::vector<std::optional<sketch::SurfaceHit>> hits(rays.size());
        own.intersect_all(rays, hits, sketch::SurfaceFilter::meshes_only());
        std::vector<std::uint32_t> chosen;
        for (const auto& h : hits)
          if (h) chosen.push_back(static_cast<std::uint32_t>(h->triangle));
        return chosen;
      });

  sketch::Scene scene;
  if (query.bvh) scene.add_mesh(query.piece.mesh, query.bvh);
  // The placement rule of the app and the CLI (a no-op while the plugin's scene has no plane).
  stroke.settings = sketch::on_active_plane(stroke.settings, scene, 0);
  sketch::DrawnStroke drawn = sketch::draw_stroke(scene, std::move(stroke));
  sketchpv::to_global_ids(drawn.projection, query.piece);
  // Rank 0 holds the result; the others the same arrays and field data, without points.
  if (!controller || controller->GetLocalProcessId() == 0) {
    sketchpv::CurveBuilder builder;
    builder.add(
        sketch::evaluate_curve(drawn.curve, drawn.projection, drawn.width, this->SamplesPerSegment),
        0);
    builder.finish(curve_out);
    sketchpv::hits_to_poly_data(drawn.projection, drawn.stroke.samples, hits_out);
  } else {
    sketchpv::empty_curve_outputs(curve_out, hits_out);
  }
  add_scalar(curve_out->GetFieldData(), "length", drawn.length());
  add_scalar(curve_out->GetFieldData(), "tolerance", drawn.curve.tolerance);
  add_scalar(curve_out->GetFieldData(), "pixel", drawn.curve.pixel);
  add_scalar(curve_out->GetFieldData(), "segments",
             static_cast<double>(drawn.curve.segments.size()));
  add_scalar(hits_out->GetFieldData(), "samples", static_cast<double>(drawn.stroke.samples.size()));
  return 1;
}

void vtkSketchStrokeProjection::PrintSelf(ostream& os, vtkIndent indent) {
  this->Superclass::PrintSelf(os, indent);
  os << indent << "CameraPosition: " << this->CameraPosition[0] << " " << this->CameraPosition[1]
     << " " << this->CameraPosition[2] << "\n";
  os << indent << "CameraFileName: " << (this->CameraFileName ? this->CameraFileName : "") << "\n";
  os << indent << "StrokeFileName: " << (this->StrokeFileName ? this->StrokeFileName : "") << "\n";
  os << indent << "Placement: " << this->Placement << " OnMiss: " << this->OnMiss << "\n";
  os << indent << "TolerancePx: " << this->TolerancePx << "\n";
}
