// SPDX-License-Identifier: GPL-3.0-or-later
// Loading meshes from files: PLY, OBJ, OFF and STL with libsketch's own readers (in the file's
// precision), VTP and legacy VTK through VTK's readers.
#pragma once

#include <string>

#include "sketch/cancel.h"
#include "sketch/mesh/mesh.h"
#include "sketch/mesh/off_file.h"

class vtkAlgorithm;

namespace sketch::app {

struct LoadedMesh {
  TriangleMesh mesh;
  MeshReport report;  ///< what validation found; report.warning() is empty when all is well
};

/// Throws sketch::MeshFileError naming the file and what is wrong: unreadable, a directory,
/// unknown extension, malformed, no triangles, or indices out of range. With `cancel`, throws
/// sketch::Cancelled once it asks to stop: libsketch's readers poll it as they read, VTK's
/// readers through abort_when_cancelled (they stop where they check AbortExecute, else at
/// their end).
LoadedMesh load_mesh(const std::string& path, const CancelToken* cancel = nullptr);

/// Sets `algorithm`'s AbortExecute on its next progress event once `cancel` asks to stop (a
/// progress observer; nothing when cancel is null). The caller still checks `cancel` after
/// Update(): an aborted algorithm's output is incomplete.
void abort_when_cancelled(vtkAlgorithm* algorithm, const CancelToken* cancel);

/// File name extensions load_mesh understands, lower case with the dot (".ply", ...).
const char* supported_mesh_extensions();

}  // namespace sketch::app
