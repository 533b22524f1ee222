# SPDX-License-Identifier: GPL-3.0-or-later
# sketch_ray_sets: the rays that `sketch3d-cli bench` (app/bench), the micro-benchmarks
# (tests/bench) and the CGAL validation (tests/validation) cast, made by one module with fixed
# seeds. It depends on libsketch alone, so the validation links it without Qt or VTK and the
# bench without CGAL. Its unit test is tests/validation/ray_sets_test.cpp (exact checks by CGAL).
add_library(sketch_ray_sets STATIC
  src/aiming.cpp
  src/edge_rays.cpp
  src/random_rays.cpp
  src/ray_set.cpp
  src/sampling.cpp
  src/shared_edges.cpp
  src/stroke_rays.cpp
  src/vertex_rays.cpp
)
target_include_directories(sketch_ray_sets PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(sketch_ray_sets PUBLIC sketch::sketch)
target_compile_options(sketch_ray_sets PRIVATE -Wall -Wextra)
