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
  stl_file_test.cpp
  triangle_test.cpp
  wide_bvh_test.cpp
)
target_link_libraries(sketch_unit_tests PRIVATE sketch::sketch GTest::gtest_main)
target_compile_definitions(sketch_unit_tests PRIVATE
  SKETCH_TEST_DATA="${CMAKE_SOURCE_DIR}/tests/data")
gtest_discover_tests(sketch_unit_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)
add_subdirectory(camera)
