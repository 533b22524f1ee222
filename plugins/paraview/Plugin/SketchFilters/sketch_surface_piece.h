// SPDX-License-Identifier: GPL-3.0-or-later
// A rank's piece of a filter's surface input as a sketch::TriangleMesh (through the shared
// adapter, adapters/vtk) with the global id of every triangle.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "sketch/mesh/mesh.h"
#include "sketch/strokes/projection.h"

class vtkDataObject;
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

/// The surface of any dataset (vtkDataSetSurfaceFilter unless it is polydata): polygons
/// fan-triangulated in cell order, then triangle strips, as `sketch3d-cli` loads a mesh file.
/// Global ids come from kFirstTriangleArray when present (then `*has_global_ids` is true),
/// otherwise they are the local triangle numbers. Throws std::runtime_error for a composite
/// input, std::range_error for a point beyond sketch::kMaxCoordinate.
SurfacePiece surface_piece(vtkDataObject* input, bool* has_global_ids = nullptr);

/// The polydata the surface filter would give (the input itself for polydata).
vtkPolyData* surface_of(vtkDataObject* input, vtkPolyData* scratch);

/// Replaces local triangle ids of `projected` (indices into `piece`) by global ids.
void to_global_ids(sketch::ProjectedStroke& projected, const SurfacePiece& piece);

}  // namespace sketchpv
