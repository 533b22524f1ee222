// SPDX-License-Identifier: GPL-3.0-or-later
// Factories of the engine adapters; each is defined in its library's own .cpp and only
// compiled when that library was found (SKETCH_BENCH_HAVE_EMBREE, _CGAL, _VTK).
#pragma once

#include <memory>

#include "bench/engine.h"

namespace sketch::bench {

/// stroke: a StrokeCaster over the rays in order (packets); plain: MeshBvh::closest_hit per ray;
/// stream: MeshBvh::closest_hits.
enum class SketchMode { stroke, plain, stream };
std::unique_ptr<Engine> make_sketch_engine(SketchMode mode);
std::unique_ptr<Engine> make_embree_engine(bool robust);
std::unique_ptr<Engine> make_cgal_engine();
enum class VtkLocator { static_cell, obb_tree };
std::unique_ptr<Engine> make_vtk_engine(VtkLocator locator);

}  // namespace sketch::bench
