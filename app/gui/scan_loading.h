// SPDX-License-Identifier: GPL-3.0-or-later
// Loading a mesh and building its BVH off the UI thread.
#pragma once

#include <vtkSmartPointer.h>

#include <functional>
#include <memory>
#include <string>

#include "sketch/bvh/mesh_bvh.h"
#include "sketch/cancel.h"
#include "sketch/mesh/mesh.h"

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

/// What load_scan is doing, in order.
enum class LoadStage { reading, indexing, preparing_view };

/// Blocking; call from a worker thread. Throws sketch::MeshFileError with a message naming the
/// file. `cancel` is polled all along (by the reader, the BVH build and VTK's normals filter);
/// a cancelled load throws sketch::Cancelled within milliseconds of the request. `stage`, when
/// given, is called (on this thread) as each stage starts.
LoadedScan load_scan(const std::string& path, const CancelToken* cancel = nullptr,
                     const std::function<void(LoadStage)>& stage = {});

}  // namespace sketch::gui
