// Loading a mesh and building its BVH off the UI thread.
#pragma once

#include <vtkSmartPointer.h>

#include <atomic>
#include <memory>
#include <string>

#include "sketch/mesh.h"
#include "sketch/mesh_bvh.h"

class vtkPolyData;

namespace sketch::gui {

/// A mesh ready for the scene: the core's mesh and BVH, and what VTK draws.
struct LoadedScan {
  std::string path;
  std::shared_ptr<const TriangleMesh> mesh;
  std::shared_ptr<const MeshBvh> bvh;    ///< refers to *mesh
  vtkSmartPointer<vtkPolyData> surface;  ///< with point normals, for shading
  std::string warning;                   ///< validation warning, empty when clean
  double load_ms = 0;
  double build_ms = 0;
};

/// Blocking; call from a worker thread. Throws sketch::MeshFileError with a message naming the
/// file. `cancelled` is polled between stages; a cancelled load throws std::runtime_error.
LoadedScan load_scan(const std::string& path, const std::atomic<bool>* cancelled = nullptr);

}  // namespace sketch::gui
