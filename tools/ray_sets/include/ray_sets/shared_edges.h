// SPDX-License-Identifier: GPL-3.0-or-later
// The edges of a mesh that two or more usable triangles share: where the edge and vertex rays aim.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "sketch/mesh/mesh.h"

namespace sketch::rays {

/// An edge shared by at least two usable triangles (the first two are kept).
struct SharedEdge {
  std::uint32_t a, b;              ///< vertex ids, a < b
  std::array<std::uint32_t, 2> t;  ///< two triangles that contain the edge
  std::uint32_t uses = 2;          ///< how many usable triangles contain it (2: manifold)
};

/// All edges shared by two or more usable triangles, ordered by (a, b).
std::vector<SharedEdge> shared_edges(const TriangleMesh& mesh);

}  // namespace sketch::rays
