# Validation of sketch's BVH closest hit against CGAL's AABB tree and exact predicates, on
# CGAL's mesh collection (Debian package libcgal-demo) and on synthetic meshes.
find_package(CGAL REQUIRED)

set(SKETCH_CGAL_DATA_ARCHIVE "/usr/share/doc/libcgal-dev/data.tar.gz"
    CACHE FILEPATH "CGAL's data archive (Debian package libcgal-demo)")
if(NOT EXISTS "${SKETCH_CGAL_DATA_ARCHIVE}")
  message(FATAL_ERROR
    "Validation tests need CGAL's mesh collection at ${SKETCH_CGAL_DATA_ARCHIVE}: install the "
    "Debian package libcgal-demo (apt-get install libcgal-demo), point "
    "SKETCH_CGAL_DATA_ARCHIVE at the archive, or configure with -DSKETCH_BUILD_VALIDATION=OFF.")
endif()

# Keep in sync with the meshes the tests load (validation_test.cpp).
set(SKETCH_VALIDATION_MESHES
  bunny00 refined_elephant armadillo elephant-with-holes
  degtri_sliding cube-ouvert hole fold open_cube triangular_hole corner_with_hole
  hedra_open mesh_with_border quads_to_stitch cube tetrahedron icosahedron sphere pipe)
set(_patterns "")
set(_missing FALSE)
set(_data_dir "${CMAKE_CURRENT_BINARY_DIR}/cgal-data")
foreach(m IN LISTS SKETCH_VALIDATION_MESHES)
  list(APPEND _patterns "data/meshes/${m}.off")
  if(NOT EXISTS "${_data_dir}/data/meshes/${m}.off")
    set(_missing TRUE)
  endif()
endforeach()
if(_missing)
  message(STATUS "Extracting validation meshes from ${SKETCH_CGAL_DATA_ARCHIVE}")
  file(ARCHIVE_EXTRACT INPUT "${SKETCH_CGAL_DATA_ARCHIVE}" DESTINATION "${_data_dir}"
       PATTERNS ${_patterns})
endif()
foreach(m IN LISTS SKETCH_VALIDATION_MESHES)
  if(NOT EXISTS "${_data_dir}/data/meshes/${m}.off")
    message(FATAL_ERROR "${m}.off is not in ${SKETCH_CGAL_DATA_ARCHIVE} (package libcgal-demo)")
  endif()
endforeach()

add_executable(sketch_validation_tests
  comparison.cpp
  exact_reference.cpp  # the only file that includes CGAL
  ray_sets.cpp
  synthetic_meshes.cpp
  validation_test.cpp
)
target_link_libraries(sketch_validation_tests PRIVATE sketch::sketch CGAL::CGAL GTest::gtest_main)
target_compile_definitions(sketch_validation_tests PRIVATE
  SKETCH_VALIDATION_MESH_DIR="${_data_dir}/data/meshes")
target_compile_options(sketch_validation_tests PRIVATE -Wall -Wextra)
gtest_discover_tests(sketch_validation_tests
  PROPERTIES LABELS validation TIMEOUT 150
  DISCOVERY_TIMEOUT 60)
