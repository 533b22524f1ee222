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
#include "sketch/strokes/drawn_stroke.h"
#include "sketch/strokes/scene.h"
#include "sketch/strokes/stroke_csv.h"
#include "sketch_parallel.h"
#include "sketch_vtk_adapter.h"

vtkStandardNewMacro(vtkSketchStrokeProjection);

namespace {

void add_scalar(vtkFieldData* fd, const char* name, double value) {
  vtkNew<vtkDoubleArray> a;
  a->SetName(name);
  a->InsertNextValue(value);
  fd->AddArray(a);
}

}  // namespace

vtkSketchStrokeProjection::vtkSketchStrokeProjection() {
  this->SetNumberOfInputPorts(2);
  this->SetNumberOfOutputPorts(2);
}

vtkSketchStrokeProjection::~vtkSketchStrokeProjection() {
  this->SetCameraFileName(nullptr);
  this->SetStrokeFileName(nullptr);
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

  bool has_ids = false;
  sketchpv::SurfacePiece local;
  try {
    local = sketchpv::surface_piece(surface, 0, &has_ids);
  } catch (const std::exception& e) {
    vtkErrorMacro(<< e.what());
    local = {};
  }
  sketchpv::SurfacePiece piece;
  if (controller) {
    // Without SketchTriangleNumbering upstream, pieces are numbered in rank order.
    const std::int64_t offset =
        sketchpv::exclusive_offset(controller, static_cast<std::int64_t>(local.size()));
    if (!has_ids)
      for (std::int64_t& id : local.global_ids)
        id += offset;
    // Each rank's closest hit of every sample ray, gathered: the candidates.
    std::vector<std::uint32_t> chosen;
    if (local.size() > 0) {
      sketch::Scene own;
      own.add_mesh(local.mesh);
      const sketch::CameraRays camera(stroke.camera);
      std::vector<sketch::RayD> rays;
      for (const sketch::PenSample& p : stroke.samples)
        rays.push_back(camera.ray(p.x, p.y));
      std::vector<std::optional<sketch::SurfaceHit>> hits(rays.size());
      own.intersect_all(rays, hits, sketch::SurfaceFilter::meshes_only());
      for (const auto& h : hits)
        if (h) chosen.push_back(static_cast<std::uint32_t>(h->triangle));
      std::sort(chosen.begin(), chosen.end());
      chosen.erase(std::unique(chosen.begin(), chosen.end()), chosen.end());
    }
    piece = sketchpv::gather_triangles(controller, local, chosen);
  } else {
    piece = std::move(local);
  }

  sketch::Scene scene;
  if (piece.size() > 0) scene.add_mesh(piece.mesh);
  sketch::DrawnStroke drawn = sketch::draw_stroke(scene, std::move(stroke));
  sketchpv::to_global_ids(drawn.projection, piece);
  if (controller && controller->GetLocalProcessId() != 0) return 1;  // rank 0 holds the result

  const auto evaluated =
      sketch::evaluate_curve(drawn.curve, drawn.projection, drawn.width, this->SamplesPerSegment);
  sketchpv::CurveBuilder builder;
  builder.add(evaluated, 0);
  builder.finish(curve_out);
  add_scalar(curve_out->GetFieldData(), "length", drawn.length());
  add_scalar(curve_out->GetFieldData(), "tolerance", drawn.curve.tolerance);
  add_scalar(curve_out->GetFieldData(), "pixel", drawn.curve.pixel);
  add_scalar(curve_out->GetFieldData(), "segments",
             static_cast<double>(drawn.curve.segments.size()));
  sketchpv::hits_to_poly_data(drawn.projection, drawn.stroke.samples, hits_out);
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
