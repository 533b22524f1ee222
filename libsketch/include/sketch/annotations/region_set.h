// SPDX-License-Identifier: BSD-3-Clause
// Several regions of one mesh in one cut mesh: each face labelled with the region it lies in,
// for exporting a whole annotated scan at once (sketch3d-cli region without --id).
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "sketch/annotations/region.h"

namespace sketch {

/// A region and the id of the annotation whose closed curve bounds it.
struct LabelledRegion {
  int id = 0;
  const Region* region = nullptr;  ///< cut with RegionDetail::cut_mesh
};

/// The mesh cut along every region's curve. `cut.inside` is 1 on faces inside any region;
/// `region` holds, per face, the id of the innermost region holding it (of those that hold it,
/// the one of smallest area: a region drawn inside another keeps its own id), or 0.
struct RegionSetCut {
  CutMesh cut;
  std::vector<std::int32_t> region;
};

/// Puts the regions' cut meshes together: the mesh's triangles in order, each one no curve
/// changed as it is, each one a curve split (or touched, adding points on its edges) replaced
/// by that region's pieces. The points are the mesh's vertices (same numbering), then each
/// region's own points in the order given. Exact: no point is computed again. Throws
/// RegionError when the regions are on different meshes, or when the curves of two of them
/// change the same triangle (they cross, touch or run within one triangle of each other):
/// such regions can only be exported one at a time.
RegionSetCut combine_regions(const Scene& scene, std::span<const LabelledRegion> regions);

}  // namespace sketch
