# SPDX-License-Identifier: BSD-3-Clause
# libsketch: the core. C++20, no Qt, no VTK. Installable: find_package(sketch) -> sketch::sketch.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

# The sources, one folder a concept; include/sketch/<concept>/ holds the same concepts' headers.
add_library(sketch)
# io: what every reader shares: the one parse-error type and the one number parser.
target_sources(sketch PRIVATE
  src/io/number_text.cpp
  src/io/parse_error.cpp
)
# geometry: vectors, boxes, rays, triangles, planes and affine transforms.
target_sources(sketch PRIVATE
  src/geometry/affine_transform.cpp
  src/geometry/bbox.cpp
  src/geometry/plane.cpp
  src/geometry/plane_construction.cpp
  src/geometry/plane_fit.cpp
  src/geometry/triangle.cpp
)
# bvh: the BVH: SAH build, the 8-wide tree, ray and nearest-point queries, stroke coherence.
target_sources(sketch PRIVATE
  src/bvh/bvh.cpp
  src/bvh/bvh_builder.cpp
  src/bvh/closest_point.cpp
  src/bvh/huge_page_allocator.cpp
  src/bvh/mesh_bvh.cpp
  src/bvh/mesh_bvh_queries.cpp
  src/bvh/simd_support.cpp
  src/bvh/wide_bvh.cpp
)
# camera: the camera contract: display points to rays, and its JSON form.
target_sources(sketch PRIVATE
  src/camera/camera.cpp
  src/camera/camera_json.cpp
  src/camera/camera_moves.cpp
)
# geodesics: paths along the surface: the edge graph and its Dijkstra path, solver windows,
# shortening a path within the triangles it passes.
target_sources(sketch PRIVATE
  src/geodesics/edge_graph.cpp
  src/geodesics/geodesic_window.cpp
  src/geodesics/mesh_point.cpp
  src/geodesics/path_shortening.cpp
  src/geodesics/straighten.cpp
  src/geodesics/surface_join.cpp
  src/geodesics/surface_projection.cpp
)
# mesh: triangle meshes and our readers of PLY, OBJ, OFF and STL; content hashes of mesh files.
target_sources(sketch PRIVATE
  src/mesh/content_hash.cpp
  src/mesh/mesh.cpp
  src/mesh/mesh_adjacency.cpp
  src/mesh/obj_file.cpp
  src/mesh/off_file.cpp
  src/mesh/ply_file.cpp
  src/mesh/stl_file.cpp
)
# strokes: strokes into 3D curves: the scene, projection, resampling, smoothing, fitting, snapping.
target_sources(sketch PRIVATE
  src/strokes/active_plane.cpp
  src/strokes/bezier.cpp
  src/strokes/curve.cpp
  src/strokes/curve_fitting.cpp
  src/strokes/curve_picking.cpp
  src/strokes/drawn_stroke.cpp
  src/strokes/press_action.cpp
  src/strokes/projection.cpp
  src/strokes/resample.cpp
  src/strokes/scene.cpp
  src/strokes/smoothing.cpp
  src/strokes/snap_to_surface.cpp
  src/strokes/stroke.cpp
  src/strokes/stroke_csv.cpp
  src/strokes/stroke_plane.cpp
)
# annotations: what is drawn and marked on the surfaces: bound surface polylines, regions cut
# out of meshes, landmarks, lines and angles, and their measurements.
target_sources(sketch PRIVATE
  src/annotations/annotation.cpp
  src/annotations/landmark_template.cpp
  src/annotations/markup_pointer.cpp
  src/annotations/measurements.cpp
  src/annotations/region.cpp
  src/annotations/region_cache.cpp
  src/annotations/region_split.cpp
  src/annotations/region_export.cpp
  src/annotations/region_set.cpp
  src/annotations/region_sides.cpp
  src/annotations/smooth_form.cpp
  src/annotations/surface_path.cpp
  src/annotations/surface_path_walk.cpp
  src/annotations/transfer.cpp
)
# editing: changing a drawn curve after drawing it (its knots), its surface paths made again.
target_sources(sketch PRIVATE
  src/editing/knot_editing.cpp
)
# document: the .sketch.json document, its atomic saves, and the exports.
target_sources(sketch PRIVATE
  src/document/annotation_json.cpp
  src/document/atomic_file.cpp
  src/document/csv_export.cpp
  src/document/document_contents.cpp
  src/document/document_file.cpp
  src/document/document_json.cpp
  src/document/export_document.cpp
  src/document/import_stage.cpp
  src/document/interop_support.cpp
  src/document/json_reading.cpp
  src/document/markups_export.cpp
  src/document/markups_import.cpp
  src/document/obj_export.cpp
  src/document/pickpoints_file.cpp
  src/document/preserved_json.cpp
  src/document/stroke_json.cpp
  src/document/vtp_export.cpp
  src/document/web_annotation_export.cpp
)
add_library(sketch::sketch ALIAS sketch)
target_include_directories(sketch PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# Private headers that two concepts share are included by folder ("document/json_reading.h").
target_include_directories(sketch PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_compile_features(sketch PUBLIC cxx_std_20)
target_compile_options(sketch PRIVATE -Wall -Wextra -Wpedantic)
# No fused multiply-add contraction: the watertight test relies on each product and difference
# rounding on its own (with FMA, neighbouring triangles round a shared edge differently).
target_compile_options(sketch PRIVATE -ffp-contract=off)
# Parallel BVH build.
find_package(TBB REQUIRED)
# nlohmann-json is header-only and used only inside the camera and document sources.
# BUILD_INTERFACE: no public header includes it, so an installed libsketch does not need it.
find_package(nlohmann_json 3 REQUIRED)
target_link_libraries(sketch PRIVATE $<BUILD_INTERFACE:nlohmann_json::nlohmann_json>)
target_link_libraries(sketch PRIVATE TBB::tbb)
# SIMD level of the BVH queries: sse4 (x86-64-v2, runs on any x86-64 CPU of the last decade)
# or avx2 (x86-64-v3: AVX2/FMA). Only the kernel translation units get the -march flag; the rest
# of libsketch is baseline x86-64, so the CPU check (src/bvh/simd_support.cpp, run by the MeshBvh
# constructor before any kernel can run) works, and refuses cleanly, on any x86-64 CPU.
# tests/unit/simd_baseline_objects.sh checks the other objects hold no later instruction.
set(SKETCH_SIMD "sse4" CACHE STRING "SIMD level of libsketch: sse4 (portable default) or avx2")
set_property(CACHE SKETCH_SIMD PROPERTY STRINGS sse4 avx2)
set(SKETCH_SIMD_KERNELS src/bvh/mesh_bvh_queries.cpp)
set_property(TARGET sketch PROPERTY SKETCH_SIMD_KERNELS ${SKETCH_SIMD_KERNELS})
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  if(SKETCH_SIMD STREQUAL "avx2")
    set(SKETCH_SIMD_MARCH -march=x86-64-v3)
  elseif(SKETCH_SIMD STREQUAL "sse4")
    set(SKETCH_SIMD_MARCH -march=x86-64-v2)
  else()
    message(FATAL_ERROR "SKETCH_SIMD must be sse4 or avx2, not '${SKETCH_SIMD}'")
  endif()
  set_source_files_properties(${SKETCH_SIMD_KERNELS} PROPERTIES COMPILE_OPTIONS ${SKETCH_SIMD_MARCH})
  string(TOUPPER "${SKETCH_SIMD}" _sketch_simd_upper)
  set_source_files_properties(src/bvh/simd_support.cpp PROPERTIES
    COMPILE_DEFINITIONS SKETCH_SIMD_LEVEL_${_sketch_simd_upper})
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

# tablet: HID descriptors, report decoding, .hid recordings, area mapping, pressure curves
# and the device-independent session (no hidapi, no device I/O). Its own list, because the
# fuzz targets (tests/fuzz) compile these sources again with -fsanitize=fuzzer.
add_subdirectory(src/tablet)
