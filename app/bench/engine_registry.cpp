// SPDX-License-Identifier: GPL-3.0-or-later
// Engine names as --engines spells them, and which of them this build has.
#include <utility>

#include "bench/engine_factories.h"

namespace sketch::bench {

std::vector<std::string> known_engines() {
  return {"sketch",        "sketch-plain", "sketch-stream", "embree",
          "embree-robust", "cgal",         "vtk-static",    "vtk-obb"};
}

std::unique_ptr<Engine> make_engine(const std::string& name) {
  if (name == "sketch") return make_sketch_engine(SketchMode::stroke);
  if (name == "sketch-plain") return make_sketch_engine(SketchMode::plain);
  if (name == "sketch-stream") return make_sketch_engine(SketchMode::stream);
#ifdef SKETCH_BENCH_HAVE_EMBREE
  if (name == "embree") return make_embree_engine(false);
  if (name == "embree-robust") return make_embree_engine(true);
#endif
#ifdef SKETCH_BENCH_HAVE_CGAL
  if (name == "cgal") return make_cgal_engine();
#endif
#ifdef SKETCH_BENCH_HAVE_VTK
  if (name == "vtk-static") return make_vtk_engine(VtkLocator::static_cell);
  if (name == "vtk-obb") return make_vtk_engine(VtkLocator::obb_tree);
#endif
  return nullptr;
}

std::vector<std::string> available_engines() {
  std::vector<std::string> names;
  for (const std::string& n : known_engines())
    if (make_engine(n)) names.push_back(n);
  return names;
}

}  // namespace sketch::bench
