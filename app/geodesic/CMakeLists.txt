# SPDX-License-Identifier: GPL-3.0-or-later
# Exact shortest paths on meshes through CGAL's Surface_mesh_shortest_path (GPL): kept out of
# libsketch, linked into sketch3d-cli (`geodesic`). CGAL is in one translation unit.
find_package(CGAL REQUIRED)
add_library(sketch_geodesic STATIC distance_field.cpp geodesic_path.cpp surface_distances.cpp
  windowed_path.cpp)
# Heat_method_3 (distance_field.cpp only) solves with Eigen.
find_package(Eigen3 3.3 REQUIRED)
set_source_files_properties(distance_field.cpp PROPERTIES COMPILE_DEFINITIONS CGAL_EIGEN3_ENABLED
  INCLUDE_DIRECTORIES "${EIGEN3_INCLUDE_DIR}")
target_include_directories(sketch_geodesic PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(sketch_geodesic PUBLIC sketch::sketch PRIVATE CGAL::CGAL)
target_compile_options(sketch_geodesic PRIVATE -Wall -Wextra)
