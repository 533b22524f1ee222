// SPDX-License-Identifier: GPL-3.0-or-later
// A filter's surface input as a mesh with its BVH, kept between executions: converting the
// surface and building its BVH are the costly steps, and changing a filter property (a width,
// a distance, the camera) does not change them. They are done again only when the input is
// another data object or has been modified (its MTime covers its points, cells and arrays).
#pragma once

#include <memory>

#include <vtkType.h>

#include "sketch/bvh/mesh_bvh.h"
#include "sketch_surface_piece.h"

class vtkDataObject;

namespace sketchpv {

/// A rank's piece of the surface (local or SketchTriangleNumbering's global ids) and the BVH
/// over it (null when the piece has no triangles).
struct CachedSurface {
  SurfacePiece piece;
  bool has_global_ids = false;
  std::shared_ptr<const sketch::MeshBvh> bvh;
};

class SurfaceCache {
 public:
  /// The surface of `input`, built when `input` is not the one of the last call or was modified
  /// since. Throws as surface_piece does; the cache is then empty (the next call tries again).
  const CachedSurface& get(vtkDataObject* input);
  /// How many times a surface was built (converted and its BVH built) since construction.
  int builds() const { return builds_; }

 private:
  CachedSurface surface_;
  const vtkDataObject* input_ = nullptr;  ///< compared, never dereferenced
  vtkMTimeType mtime_ = 0;
  bool valid_ = false;
  int builds_ = 0;
};

}  // namespace sketchpv
