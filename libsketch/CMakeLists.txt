# libsketch: the core. C++20, no Qt, no VTK. Installable: find_package(sketch) -> sketch::sketch.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

add_library(sketch
  src/bbox.cpp
  src/bvh.cpp
  src/bvh_builder.cpp
  src/camera.cpp
  src/closest_point.cpp
  src/huge_page_allocator.cpp
  src/mesh.cpp
  src/mesh_bvh.cpp
  src/obj_file.cpp
  src/off_file.cpp
  src/plane.cpp
  src/plane_fit.cpp
  src/ply_file.cpp
  src/stroke_csv.cpp
  src/triangle.cpp
  src/wide_bvh.cpp
)
add_library(sketch::sketch ALIAS sketch)
target_include_directories(sketch PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(sketch PUBLIC cxx_std_20)
target_compile_options(sketch PRIVATE -Wall -Wextra -Wpedantic)
# No fused multiply-add contraction: the watertight test relies on each product and difference
# rounding on its own (with FMA, neighbouring triangles round a shared edge differently).
target_compile_options(sketch PRIVATE -ffp-contract=off)
# Parallel BVH build.
find_package(TBB REQUIRED)
target_link_libraries(sketch PRIVATE TBB::tbb)
# SIMD level of the BVH traversal: sse4 (x86-64-v2, runs on any x86-64 CPU of the last decade)
# or avx2 (x86-64-v3: AVX2/FMA; MeshBvh refuses to build on a CPU without it).
set(SKETCH_SIMD "sse4" CACHE STRING "SIMD level of libsketch: sse4 (portable default) or avx2")
set_property(CACHE SKETCH_SIMD PROPERTY STRINGS sse4 avx2)
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  if(SKETCH_SIMD STREQUAL "avx2")
    target_compile_options(sketch PRIVATE -march=x86-64-v3)
  elseif(SKETCH_SIMD STREQUAL "sse4")
    target_compile_options(sketch PRIVATE -march=x86-64-v2)
  else()
    message(FATAL_ERROR "SKETCH_SIMD must be sse4 or avx2, not '${SKETCH_SIMD}'")
  endif()
endif()
set_target_properties(sketch PROPERTIES POSITION_INDEPENDENT_CODE ON EXPORT_NAME sketch)

install(TARGETS sketch EXPORT sketchTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/sketch DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT sketchTargets NAMESPACE sketch:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/sketch)
configure_package_config_file(sketchConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/sketchConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/sketch)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/sketchConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/sketchConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/sketchConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/sketch)

# Parts of the core kept in their own folders add their sources to the same library.
add_subdirectory(src/tablet)
add_subdirectory(src/strokes)
