// Reading Object File Format (.off) meshes, the format of CGAL's mesh collection.
#pragma once

#include <istream>
#include <stdexcept>
#include <string>

#include "sketch/mesh.h"

namespace sketch {

/// A mesh file that cannot be read: the message names the file, the line and what is wrong.
class MeshFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Reads OFF (also COFF/NOFF/STOFF headers, comments, faces of any size, colours after the
/// face indices ignored). Polygons are fan-triangulated in file order.
TriangleMesh read_off(std::istream& in, const std::string& name);
TriangleMesh read_off_file(const std::string& path);

}  // namespace sketch
