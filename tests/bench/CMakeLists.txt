# SPDX-License-Identifier: GPL-3.0-or-later
# Google Benchmark micro-benchmarks of the BVH build and traversal (not run by ctest):
#   build/tests/bench/sketch_micro_bench [--benchmark_filter=...]
find_package(benchmark QUIET)
if(NOT benchmark_FOUND)
  message(STATUS "Google Benchmark not found: tests/bench is skipped (apt-get install libbenchmark-dev)")
  return()
endif()
add_executable(sketch_micro_bench bvh_bench.cpp)
target_link_libraries(sketch_micro_bench PRIVATE sketch::sketch sketch_ray_sets benchmark::benchmark)
target_include_directories(sketch_micro_bench PRIVATE ${CMAKE_SOURCE_DIR}/tests/unit)
target_compile_definitions(sketch_micro_bench PRIVATE
  SKETCH_CGAL_MESH_DIR="${SKETCH_CGAL_MESH_DIR}")

# Annotating a 1M-triangle scan: closing a loop, its region, measuring 1,000 annotations:
#   build/tests/bench/sketch_annotation_bench
add_executable(sketch_annotation_bench annotation_bench.cpp)
target_link_libraries(sketch_annotation_bench PRIVATE sketch::sketch benchmark::benchmark)
target_include_directories(sketch_annotation_bench PRIVATE ${CMAKE_SOURCE_DIR}/tests/unit)

# Geodesics on a scan ($SKETCH_SCAN, else the sample dragon): the preview, the exact path on its
# window against CGAL on the whole mesh, distance fields:
#   SKETCH_SCAN=$(scripts/fetch-dragon.sh) build/tests/bench/sketch_geodesic_bench
if(TARGET sketch_geodesic)
  add_executable(sketch_geodesic_bench geodesic_bench.cpp)
  target_link_libraries(sketch_geodesic_bench PRIVATE sketch_geodesic benchmark::benchmark)
  target_compile_definitions(sketch_geodesic_bench PRIVATE
    SKETCH_SAMPLE_SCAN="${CMAKE_SOURCE_DIR}/resources/sample/dragon.ply")
endif()

# Dragging a knot of a curve drawn on a scan ($SKETCH_SCAN, else the sample dragon):
#   SKETCH_SCAN=$(scripts/fetch-dragon.sh) build/tests/bench/sketch_editing_bench
add_executable(sketch_editing_bench editing_bench.cpp)
target_link_libraries(sketch_editing_bench PRIVATE sketch::sketch benchmark::benchmark)
target_compile_definitions(sketch_editing_bench PRIVATE
  SKETCH_SAMPLE_SCAN="${CMAKE_SOURCE_DIR}/resources/sample/dragon.ply")
