# SPDX-License-Identifier: GPL-3.0-or-later
find_package(GTest REQUIRED)
include(GoogleTest)

# CGAL's mesh collection from Debian's libcgal-demo: real scans and hard cases, extracted at
# configure time (nothing is downloaded).
set(SKETCH_CGAL_DATA_ARCHIVE /usr/share/doc/libcgal-dev/data.tar.gz CACHE FILEPATH
  "data.tar.gz of Debian's libcgal-demo (CGAL's data/meshes collection)")
set(SKETCH_CGAL_MESH_DIR ${CMAKE_BINARY_DIR}/tests/data/cgal/data/meshes)
if(EXISTS ${SKETCH_CGAL_DATA_ARCHIVE})
  if(NOT EXISTS ${SKETCH_CGAL_MESH_DIR}/bunny00.off)
    file(ARCHIVE_EXTRACT INPUT ${SKETCH_CGAL_DATA_ARCHIVE}
      DESTINATION ${CMAKE_BINARY_DIR}/tests/data/cgal PATTERNS data/meshes)
  endif()
else()
  message(FATAL_ERROR "${SKETCH_CGAL_DATA_ARCHIVE} not found: install Debian's libcgal-demo "
    "(the tests use CGAL's mesh collection), or set SKETCH_CGAL_DATA_ARCHIVE")
endif()

add_subdirectory(support)
add_subdirectory(unit)
if(SKETCH_BUILD_APP)
  add_subdirectory(app)
  add_subdirectory(cli)
  add_subdirectory(vtk)
  add_subdirectory(cli/strokes)
  add_subdirectory(cli/annotations)
  add_subdirectory(geodesic)
  # The source tree's own checks (format, clang-tidy, licences) run with the full build.
  add_subdirectory(lint)
endif()
if(SKETCH_BUILD_VALIDATION)
  add_subdirectory(validation)
endif()
add_subdirectory(install)
add_subdirectory(unit/tablet)
add_subdirectory(unit/strokes)
add_subdirectory(unit/annotations)
add_subdirectory(fuzz)
# Google Benchmark micro-benchmarks (built, not run by ctest).
if(SKETCH_BUILD_BENCH)
  add_subdirectory(bench)
endif()
