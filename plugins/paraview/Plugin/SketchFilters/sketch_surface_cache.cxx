// SPDX-License-Identifier: GPL-3.0-or-later
#include "sketch_surface_cache.h"

#include <vtkDataObject.h>

namespace sketchpv {

const CachedSurface& SurfaceCache::get(vtkDataObject* input) {
  // The MTime is global and increasing: a new object at a freed one's address has another.
  const vtkMTimeType mtime = input ? input->GetMTime() : 0;
  if (input == input_ && mtime == mtime_ && valid_) return surface_;
  surface_ = {};
  valid_ = false;
  CachedSurface built;
  built.piece = surface_piece(input, &built.has_global_ids);
  if (built.piece.size() > 0)
    built.bvh = std::make_shared<const sketch::MeshBvh>(*built.piece.mesh);
  surface_ = std::move(built);
  input_ = input;
  mtime_ = mtime;
  valid_ = true;
  ++builds_;
  return surface_;
}

}  // namespace sketchpv
