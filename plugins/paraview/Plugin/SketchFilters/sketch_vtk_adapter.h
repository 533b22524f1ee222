// The one adapter between VTK data and libsketch on the plugin side: surfaces into
// sketch::TriangleMesh (with the DESIGN.md triangle numbering), strokes from polylines, curves
// and hits into vtkPolyData.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "sketch/strokes/curve.h"
#include "sketch/mesh/mesh.h"
#include "sketch/strokes/pen_sample.h"
#include "sketch/strokes/projection.h"

class vtkDataObject;
class vtkDataSet;
class vtkPolyData;

namespace sketchpv {

/// Cell array written by SketchTriangleNumbering: the global id of the first triangle of each
/// cell's fan (-1 for cells without triangles). Kept through redistribution, it lets every rank
/// name its triangles as `sketch3d-cli` numbers them in the whole mesh.
inline constexpr const char* kFirstTriangleArray = "sketch_first_triangle";

/// The triangles of one rank's piece of a surface. Triangles are sorted by global id, so the
/// BVH's tie rule (lowest triangle id) agrees with the whole mesh's.
struct SurfacePiece {
  std::shared_ptr<sketch::TriangleMesh> mesh = std::make_shared<sketch::TriangleMesh>();
  std::vector<std::int64_t> global_ids;  ///< one per triangle of `mesh`
  std::size_t size() const { return global_ids.size(); }
};

/// Number of fan triangles a polydata cell of `size` points gives (polygons and strips).
inline std::int64_t fan_triangles(std::int64_t size) {
  return size >= 3 ? size - 2 : 0;
}

/// The surface of any dataset (vtkDataSetSurfaceFilter unless it is polydata): polygons
/// fan-triangulated in cell order, then triangle strips, as `sketch3d-cli` loads a mesh file.
/// Global ids come from kFirstTriangleArray when present, otherwise they are local (plus
/// `offset`). Throws std::runtime_error for a composite input.
SurfacePiece surface_piece(vtkDataObject* input, std::int64_t offset = 0,
                           bool* has_global_ids = nullptr);

/// The polydata the surface filter would give (the input itself for polydata).
vtkPolyData* surface_of(vtkDataObject* input, vtkPolyData* scratch);

/// Pen samples from a polyline of display coordinates: the points of its first line cell in
/// order (all points in id order when there is no line); point arrays `pressure` and `time`
/// are used when present.
std::vector<sketch::PenSample> samples_from_polyline(vtkDataSet* stroke);

/// 3D polylines: each line cell of `input` as a list of points (all points when none).
std::vector<std::vector<sketch::Vec3d>> polylines_of(vtkDataSet* input);

/// Replaces local triangle ids of `projected` (indices into `piece`) by global ids.
void to_global_ids(sketch::ProjectedStroke& projected, const SurfacePiece& piece);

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

}  // namespace sketchpv
