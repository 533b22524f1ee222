# SPDX-License-Identifier: BSD-3-Clause
add_executable(sketch_unit_tests
  bbox_test.cpp
  bvh_test.cpp
  camera_test.cpp
  cancel_test.cpp
  closest_point_test.cpp
  io_test.cpp
  mesh_test.cpp
  obj_file_test.cpp
  off_file_test.cpp
  plane_test.cpp
  ply_file_test.cpp
  simd_check_test.cpp
  stl_file_test.cpp
  triangle_test.cpp
  wide_bvh_test.cpp
  geodesics/edge_graph_test.cpp
  geodesics/path_shortening_test.cpp
  geodesics/straighten_test.cpp
  geodesics/surface_projection_test.cpp
)
target_link_libraries(sketch_unit_tests PRIVATE sketch::sketch GTest::gtest_main)
target_compile_definitions(sketch_unit_tests PRIVATE
  SKETCH_TEST_DATA="${CMAKE_SOURCE_DIR}/tests/data")
gtest_discover_tests(sketch_unit_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)
# Only the SIMD kernels of libsketch may hold instructions beyond baseline x86-64.
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  get_target_property(SKETCH_SIMD_KERNELS sketch SKETCH_SIMD_KERNELS)
  string(REPLACE ";" "," SKETCH_SIMD_KERNELS "${SKETCH_SIMD_KERNELS}")
  add_test(NAME simd_baseline_objects
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/simd_baseline_objects.sh "${SKETCH_SIMD_KERNELS}"
            $<TARGET_OBJECTS:sketch>
    COMMAND_EXPAND_LISTS)
  set_tests_properties(simd_baseline_objects PROPERTIES LABELS unit)
endif()
add_subdirectory(camera)
add_subdirectory(editing)
