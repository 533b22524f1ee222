// The MPI side of the filters. Each rank queries its own piece of the surface; the triangles
// each rank found (its closest hit or nearest point for every query) are gathered on every
// rank, and the query is run again on those candidates alone. The whole mesh's answer is the
// best of the ranks' answers, and the candidates keep their global ids, vertices and vertex
// order, so the result is bit for bit the serial one (same t, barycentrics, tie rule).
#pragma once

#include <cstdint>
#include <vector>

#include "sketch_vtk_adapter.h"

class vtkMultiProcessController;

namespace sketchpv {

/// The global controller when it has more than one process, otherwise nullptr.
vtkMultiProcessController* parallel_controller();

/// Sum of `count` over the ranks before this one (0 without a controller).
std::int64_t exclusive_offset(vtkMultiProcessController* controller, std::int64_t count);

/// The lowest rank whose `has` is true, or -1.
int first_rank_with(vtkMultiProcessController* controller, bool has);

/// The union over ranks of the `chosen` triangles (indices into `local`) of every rank, sorted
/// by global id without duplicates. Every rank gets the same piece.
SurfacePiece gather_triangles(vtkMultiProcessController* controller, const SurfacePiece& local,
                              const std::vector<std::uint32_t>& chosen);

}  // namespace sketchpv
