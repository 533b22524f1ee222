# SPDX-License-Identifier: GPL-3.0-or-later
# The side-by-side ray-casting benchmark behind `sketch3d-cli bench`. Engines: sketch always;
# Embree, CGAL and VTK's locators when found (SKETCH_BENCH_HAVE_*).
add_library(sketch_bench STATIC
  bench_command.cpp
  bench_mesh.cpp
  bench_results.cpp
  engine_registry.cpp
  sketch_engine.cpp
)
target_link_libraries(sketch_bench PUBLIC sketch_vtk sketch_ray_sets)
target_compile_options(sketch_bench PRIVATE -Wall -Wextra)

find_package(embree 3 QUIET)
if(embree_FOUND)
  target_sources(sketch_bench PRIVATE embree_engine.cpp)
  target_link_libraries(sketch_bench PRIVATE embree)
  target_compile_definitions(sketch_bench PRIVATE SKETCH_BENCH_HAVE_EMBREE)
  message(STATUS "bench: Embree ${embree_VERSION} found")
else()
  message(STATUS "bench: Embree 3 not found, the embree engines are left out")
endif()

find_package(CGAL QUIET)
if(CGAL_FOUND)
  target_sources(sketch_bench PRIVATE cgal_engine.cpp)
  target_link_libraries(sketch_bench PRIVATE CGAL::CGAL)
  target_compile_definitions(sketch_bench PRIVATE SKETCH_BENCH_HAVE_CGAL)
  message(STATUS "bench: CGAL ${CGAL_VERSION} found")
else()
  message(STATUS "bench: CGAL not found, the cgal engine is left out")
endif()

find_package(VTK 9.1 QUIET COMPONENTS CommonDataModel FiltersGeneral)
if(VTK_FOUND)
  target_sources(sketch_bench PRIVATE vtk_engine.cpp)
  target_link_libraries(sketch_bench PRIVATE VTK::CommonDataModel VTK::FiltersGeneral)
  target_compile_definitions(sketch_bench PRIVATE SKETCH_BENCH_HAVE_VTK)
endif()
