// Loading meshes from files: PLY, OBJ and OFF with libsketch's own readers (in the file's
// precision), STL, VTP and legacy VTK through VTK's readers.
#pragma once

#include <string>

#include "sketch/mesh.h"
#include "sketch/off_file.h"

namespace sketch::app {

struct LoadedMesh {
  TriangleMesh mesh;
  MeshReport report;  ///< what validation found; report.warning() is empty when all is well
};

/// Throws sketch::MeshFileError naming the file and what is wrong: unreadable, unknown
/// extension, malformed, no triangles, or indices out of range.
LoadedMesh load_mesh(const std::string& path);

/// File name extensions load_mesh understands, lower case with the dot (".ply", ...).
const char* supported_mesh_extensions();

}  // namespace sketch::app
