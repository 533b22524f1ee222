// SPDX-License-Identifier: GPL-3.0-or-later
// The MPI side of the filters. Each rank queries its own piece of the surface; the triangles
// each rank found (its closest hit or nearest point for every query) are gathered on every
// rank, and the query is run again on those candidates alone. The whole mesh's answer is the
// best of the ranks' answers, and the candidates keep their global ids, vertices and vertex
// order, so the result is bit for bit the serial one (same t, barycentrics, tie rule).
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "sketch/strokes/scene.h"
#include "sketch_surface_cache.h"
#include "sketch_surface_piece.h"

class vtkMultiProcessController;

namespace sketchpv {

/// The global controller when it has more than one process, otherwise nullptr.
vtkMultiProcessController* parallel_controller();

/// Sum of `count` over the ranks before this one (0 without a controller).
std::int64_t exclusive_offset(vtkMultiProcessController* controller, std::int64_t count);

/// A copy of this rank's `local` piece (it shares the mesh) whose triangles are numbered over
/// the whole surface: without SketchTriangleNumbering's ids (`has_global_ids` false), the
/// ranks' pieces are numbered in rank order. Collective.
SurfacePiece globally_numbered(vtkMultiProcessController* controller, const SurfacePiece& local,
                               bool has_global_ids);

/// The lowest rank whose `has` is true, or -1.
int first_rank_with(vtkMultiProcessController* controller, bool has);

/// The union over ranks of the `chosen` triangles (indices into `local`) of every rank, sorted
/// by global id without duplicates. Every rank gets the same piece.
SurfacePiece gather_triangles(vtkMultiProcessController* controller, const SurfacePiece& local,
                              const std::vector<std::uint32_t>& chosen);

/// The triangles a query would answer on, with a BVH over them (null when there are none).
struct QueryPiece {
  SurfacePiece piece;
  std::shared_ptr<const sketch::MeshBvh> bvh;
};

/// What a filter queries. Serially, the cached surface itself (its BVH is not built again).
/// Under MPI, `candidates` is called with a scene over this rank's cached piece (not when it
/// has no triangles) and returns the triangles (indices into it) its queries found; those of
/// every rank are gathered and a BVH is built over them alone. Collective.
QueryPiece query_piece(
    vtkMultiProcessController* controller, const CachedSurface& surface,
    const std::function<std::vector<std::uint32_t>(const sketch::Scene&)>& candidates);

}  // namespace sketchpv
