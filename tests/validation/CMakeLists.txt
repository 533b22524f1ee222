# SPDX-License-Identifier: GPL-3.0-or-later
# Validation of sketch's BVH closest hit against CGAL's AABB tree and exact predicates, on
# CGAL's mesh collection (Debian package libcgal-demo) and on synthetic meshes.
find_package(CGAL REQUIRED)

# The meshes come from tests/CMakeLists.txt, which extracts CGAL's collection (libcgal-demo)
# into SKETCH_CGAL_MESH_DIR. Keep this list in sync with the meshes validation_test.cpp loads.
set(SKETCH_VALIDATION_MESHES
  bunny00 refined_elephant armadillo elephant-with-holes
  degtri_sliding cube-ouvert hole fold open_cube triangular_hole corner_with_hole
  hedra_open mesh_with_border quads_to_stitch cube tetrahedron icosahedron sphere pipe)
foreach(m IN LISTS SKETCH_VALIDATION_MESHES)
  if(NOT EXISTS "${SKETCH_CGAL_MESH_DIR}/${m}.off")
    message(FATAL_ERROR "${m}.off is not in ${SKETCH_CGAL_DATA_ARCHIVE} (package libcgal-demo)")
  endif()
endforeach()

add_executable(sketch_validation_tests
  closest_point_validation.cpp  # CGAL AABB tree closest_point
  comparison.cpp
  exact_reference.cpp  # CGAL's AABB tree and exact predicates
  ray_sets_test.cpp  # the shared ray sets (tools/ray_sets), checked with exact rationals
  synthetic_meshes.cpp
  validation_test.cpp
)
target_link_libraries(sketch_validation_tests PRIVATE sketch::sketch sketch_ray_sets CGAL::CGAL
  GTest::gtest_main)
target_compile_definitions(sketch_validation_tests PRIVATE
  SKETCH_VALIDATION_MESH_DIR="${SKETCH_CGAL_MESH_DIR}")
target_compile_options(sketch_validation_tests PRIVATE -Wall -Wextra)
gtest_discover_tests(sketch_validation_tests
  PROPERTIES LABELS validation TIMEOUT 150
  DISCOVERY_TIMEOUT 60)
