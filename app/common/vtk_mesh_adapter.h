// SPDX-License-Identifier: GPL-3.0-or-later
// The app's names for the shared vtkPolyData <-> TriangleMesh adapter (adapters/vtk), which
// the ParaView plugin compiles too.
#pragma once

#include "sketch_vtk/mesh_adapter.h"

namespace sketch::app {

using sketch_vtk::to_poly_data;
using sketch_vtk::to_triangle_mesh;

}  // namespace sketch::app
