// SPDX-License-Identifier: BSD-3-Clause
// Reading Object File Format (.off) meshes, the format of CGAL's mesh collection.
#pragma once

#include <istream>
#include <string>

#include "sketch/cancel.h"
#include "sketch/mesh/mesh.h"
#include "sketch/mesh/mesh_file_error.h"

namespace sketch {

/// Reads OFF (also COFF/NOFF/STOFF headers, comments, faces of any size, colours after the
/// face indices ignored). Polygons are fan-triangulated in file order. `cancel` (optional) is
/// polled at the start and every 65536 vertices and faces; Cancelled is thrown when it asks to
/// stop.
TriangleMesh read_off(std::istream& in, const std::string& name,
                      const CancelToken* cancel = nullptr);
TriangleMesh read_off_file(const std::string& path, const CancelToken* cancel = nullptr);

}  // namespace sketch
