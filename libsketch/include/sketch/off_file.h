// Reading Object File Format (.off) meshes, the format of CGAL's mesh collection.
#pragma once

#include <istream>
#include <string>

#include "sketch/mesh.h"
#include "sketch/mesh_file_error.h"

namespace sketch {

/// Reads OFF (also COFF/NOFF/STOFF headers, comments, faces of any size, colours after the
/// face indices ignored). Polygons are fan-triangulated in file order.
TriangleMesh read_off(std::istream& in, const std::string& name);
TriangleMesh read_off_file(const std::string& path);

}  // namespace sketch
