// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkSketchCurveOnSurface.h"

#include <vtkDataSet.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkMultiProcessController.h>
#include <vtkObjectFactory.h>
#include <vtkPolyData.h>
#include <vtkStreamingDemandDrivenPipeline.h>

#include <algorithm>
#include <cmath>
#include <exception>
#include <memory>

#include "sketch/document/exports.h"
#include "sketch/strokes/curve.h"
#include "sketch/strokes/curve_fitting.h"
#include "sketch/strokes/scene.h"
#include "sketch/strokes/stroke.h"
#include "sketch_curve_data.h"
#include "sketch_parallel.h"
#include "sketch_surface_cache.h"

vtkStandardNewMacro(vtkSketchCurveOnSurface);

using sketch::Vec3d;

struct vtkSketchCurveOnSurface::vtkInternals {
  sketchpv::SurfaceCache surface;
};

namespace {

struct Settings {
  int mode;
  Vec3d direction;
  bool both_ways;
  double max_distance;
};

/// Where point `p` lands on the scene's mesh (none when the scene is empty): triangle is an
/// index into that mesh.
std::optional<sketch::SurfaceHit> land(const sketch::Scene& q, const Settings& s, const Vec3d& p) {
  if (q.surface_count() == 0) return std::nullopt;
  std::optional<sketch::SurfaceHit> hit;
  if (s.mode == vtkSketchCurveOnSurface::NEAREST) {
    // libsketch's snap-to-surface: the nearest point through the BVH, normal facing p.
    sketch::SnapOptions options;
    if (s.max_distance > 0) options.max_distance = s.max_distance;
    if (auto n = q.snap(p, options)) {
      hit = n->hit;
      hit->t = n->residual;
    }
  } else {
    const auto filter = sketch::SurfaceFilter::meshes_only();
    hit = q.intersect({p, s.direction}, filter);
    if (s.both_ways) {
      auto back = q.intersect({p, -s.direction}, filter);
      if (back && (!hit || back->t < hit->t)) hit = back;
    }
  }
  if (hit && s.max_distance > 0 && length(hit->point - p) > s.max_distance) hit.reset();
  return hit;
}

}  // namespace

vtkSketchCurveOnSurface::vtkSketchCurveOnSurface() : Internals(new vtkInternals) {
  this->SetNumberOfInputPorts(2);
  this->SetNumberOfOutputPorts(2);
  // libsketch's defaults (Sketch.xml's default_values are generated from the same ones).
  const sketch::StrokeSettings defaults;
  this->SmoothingPasses = defaults.smoothing_passes;
  this->CornerAngle = defaults.corner_angle_deg;
  this->SamplesPerSegment = sketch::ExportOptions{}.points_per_segment;
}

vtkSketchCurveOnSurface::~vtkSketchCurveOnSurface() {
  delete this->Internals;
}

int vtkSketchCurveOnSurface::GetSurfaceBuilds() {
  return this->Internals->surface.builds();
}

int vtkSketchCurveOnSurface::FillInputPortInformation(int, vtkInformation* info) {
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkDataSet");
  return 1;
}

int vtkSketchCurveOnSurface::RequestUpdateExtent(vtkInformation*, vtkInformationVector** in,
                                                 vtkInformationVector*) {
  // The surface in pieces, the polylines whole on every rank.
  vtkInformation* info = in[1]->GetInformationObject(0);
  info->Set(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER(), 0);
  info->Set(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES(), 1);
  return 1;
}

int vtkSketchCurveOnSurface::RequestData(vtkInformation*, vtkInformationVector** in,
                                         vtkInformationVector* out) {
  vtkDataObject* surface = vtkDataObject::GetData(in[0], 0);
  vtkDataSet* curves = vtkDataSet::GetData(in[1], 0);
  vtkPolyData* curve_out = vtkPolyData::GetData(out, 0);
  vtkPolyData* hits_out = vtkPolyData::GetData(out, 1);
  vtkMultiProcessController* controller = sketchpv::parallel_controller();

  const auto lines = sketchpv::polylines_of(curves);
  std::vector<Vec3d> points;
  for (const auto& line : lines)
    points.insert(points.end(), line.begin(), line.end());
  Settings s{this->Mode,
             {this->Direction[0], this->Direction[1], this->Direction[2]},
             this->BothWays != 0,
             this->MaxDistance};
  if (s.mode == DIRECTION) {
    if (!(length(s.direction) > 0)) {
      vtkErrorMacro("Direction must not be zero");
      return 0;
    }
    s.direction = sketch::normalize(s.direction);
  }

  static const sketchpv::CachedSurface no_surface;
  const sketchpv::CachedSurface* cached = &no_surface;
  try {
    cached = &this->Internals->surface.get(surface);
  } catch (const std::exception& e) {
    // Go on with no triangles: the other ranks wait for this one in query_piece.
    vtkErrorMacro(<< e.what());
  }
  const sketchpv::QueryPiece query =
      sketchpv::query_piece(controller, *cached, [&](const sketch::Scene& own) {
        std::vector<std::uint32_t> chosen;
        for (const Vec3d& p : points) {
          // Both directions' hits are candidates: the nearer one is picked after gathering.
          if (s.mode == DIRECTION && s.both_ways) {
            const auto filter = sketch::SurfaceFilter::meshes_only();
            for (const Vec3d& d : {s.direction, -s.direction})
              if (auto h = own.intersect({p, d}, filter))
                chosen.push_back(static_cast<std::uint32_t>(h->triangle));
          } else if (auto h = land(own, s, p)) {
            chosen.push_back(static_cast<std::uint32_t>(h->triangle));
          }
        }
        return chosen;
      });

  // Where each point lands, then pieces: runs of landed points within one polyline.
  sketch::Scene scene;
  if (query.bvh) scene.add_mesh(query.piece.mesh, query.bvh);
  sketch::ProjectedStroke projected;
  for (const Vec3d& p : points)
    projected.points.push_back(land(scene, s, p));
  sketchpv::to_global_ids(projected, query.piece);
  if (controller && controller->GetLocalProcessId() != 0) {
    // The result is on rank 0; the others give the same arrays without points.
    sketchpv::empty_curve_outputs(curve_out, hits_out);
    return 1;
  }

  double tolerance = this->Tolerance;
  if (!(tolerance > 0)) {
    double b[6] = {0, 0, 0, 0, 0, 0};
    if (curves && curves->GetNumberOfPoints() > 0) curves->GetBounds(b);
    const double d = std::sqrt((b[1] - b[0]) * (b[1] - b[0]) + (b[3] - b[2]) * (b[3] - b[2]) +
                               (b[5] - b[4]) * (b[5] - b[4]));
    tolerance = d > 0 ? d / 1000 : 1e-3;
  }
  const double spacing = this->Spacing > 0 ? this->Spacing : 4 * tolerance;
  const sketch::PieceFit fit{spacing, tolerance, this->CornerAngle, this->SmoothingPasses};
  std::vector<sketch::PenSample> pressures(points.size());  // pressure 1 everywhere
  sketchpv::CurveBuilder builder;
  std::size_t first = 0;
  for (std::size_t line = 0; line < lines.size(); ++line) {
    const std::size_t end = first + lines[line].size();
    sketch::ProjectedStroke own;  // this polyline's pieces over the shared points
    own.points = projected.points;
    sketch::Curve3D curve;
    curve.tolerance = tolerance;
    curve.spacing = spacing;
    for (std::size_t i = first; i < end;) {
      if (!projected.points[i]) {
        ++i;
        continue;
      }
      std::size_t j = i;
      std::vector<sketch::PolylinePoint> raw;
      while (j < end && projected.points[j])
        raw.push_back({projected.points[j++]->point, 1.0});
      const auto segments = sketch::fit_piece(raw, fit);
      if (!segments.empty()) {
        curve.segments.insert(curve.segments.end(), segments.begin(), segments.end());
        curve.piece_segments.push_back(segments.size());
        own.pieces.push_back({i, j - 1});
        projected.pieces.push_back({i, j - 1});
      }
      i = j;
    }
    builder.add(sketch::evaluate_curve(curve, own, 0.0, this->SamplesPerSegment),
                static_cast<int>(line));
    first = end;
  }
  builder.finish(curve_out);
  sketchpv::hits_to_poly_data(projected, pressures, hits_out);
  return 1;
}

void vtkSketchCurveOnSurface::PrintSelf(ostream& os, vtkIndent indent) {
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Mode: " << this->Mode << "\n";
  os << indent << "Direction: " << this->Direction[0] << " " << this->Direction[1] << " "
     << this->Direction[2] << "\n";
  os << indent << "Tolerance: " << this->Tolerance << " Spacing: " << this->Spacing << "\n";
}
