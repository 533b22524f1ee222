// SPDX-License-Identifier: BSD-3-Clause
// Shared by the mesh reader fuzz targets: what every mesh a reader returns must satisfy.
#pragma once

#include <cstdint>

#include "fuzz_common.h"
#include "sketch/mesh/mesh.h"

/// Every triangle uses vertices the mesh has.
inline void check_mesh(const sketch::TriangleMesh& mesh) {
  for (const auto& t : mesh.triangles)
    for (std::uint32_t i : t)
      FUZZ_CHECK(i < mesh.positions.size());
}
