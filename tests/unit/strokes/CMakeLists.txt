# SPDX-License-Identifier: BSD-3-Clause
# Strokes into 3D curves: scene, projection, fitting, attachment, documents, exports.
add_executable(sketch_strokes_tests
  active_plane_test.cpp
  curve_picking_test.cpp
  document_test.cpp
  drawing_planes_test.cpp
  exports_test.cpp
  fitting_test.cpp
  schema_check.cpp
  press_action_test.cpp
  projection_test.cpp
  sample_limit_test.cpp
  scene_test.cpp
  strokes_test_support.cpp
)
find_package(nlohmann_json 3 REQUIRED)
target_link_libraries(sketch_strokes_tests PRIVATE sketch::sketch nlohmann_json::nlohmann_json
  GTest::gtest_main)
target_compile_definitions(sketch_strokes_tests PRIVATE
  SKETCH_STROKES_DATA="${CMAKE_SOURCE_DIR}/tests/data/strokes"
  SKETCH_SCHEMA="${CMAKE_SOURCE_DIR}/docs/sketch.schema.json")
gtest_discover_tests(sketch_strokes_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)
