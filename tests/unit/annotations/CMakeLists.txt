# SPDX-License-Identifier: BSD-3-Clause
# Annotations: bound surface polylines, regions and their areas, landmarks, measurements.
add_executable(sketch_annotations_tests
  annotation_document_test.cpp
  close_command_test.cpp
  landmark_template_test.cpp
  markups_test.cpp
  measurements_test.cpp
  mesh_adjacency_test.cpp
  region_nonmanifold_test.cpp
  region_pipeline_test.cpp
  region_set_test.cpp
  region_surfaces_test.cpp
  region_test.cpp
  smooth_form_test.cpp
  stroke_path_test.cpp
  surface_path_dragon_test.cpp
  surface_path_sweep_test.cpp
  surface_path_test.cpp
  transfer_test.cpp
  ../strokes/schema_check.cpp
  ../strokes/strokes_test_support.cpp
)
find_package(nlohmann_json 3 REQUIRED)
target_link_libraries(sketch_annotations_tests PRIVATE sketch::sketch nlohmann_json::nlohmann_json
  GTest::gtest_main)
target_compile_definitions(sketch_annotations_tests PRIVATE
  SKETCH_TEST_DATA="${CMAKE_SOURCE_DIR}/tests/data"
  SKETCH_SAMPLE_DIR="${CMAKE_SOURCE_DIR}/resources/sample"
  SKETCH_SCHEMA="${CMAKE_SOURCE_DIR}/docs/sketch.schema.json")
gtest_discover_tests(sketch_annotations_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)
