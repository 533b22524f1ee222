# SPDX-License-Identifier: GPL-3.0-or-later
# sketch3d-cli measure / region / project --close-px as a user runs them.
add_executable(sketch_cli_annotations_tests annotations_cli_test.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/../cli_runner.cpp)
target_include_directories(sketch_cli_annotations_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
find_package(nlohmann_json 3 REQUIRED)
target_link_libraries(sketch_cli_annotations_tests PRIVATE sketch::sketch
  nlohmann_json::nlohmann_json GTest::gtest_main)
target_compile_definitions(sketch_cli_annotations_tests PRIVATE
  SKETCH_CLI="$<TARGET_FILE:sketch3d-cli>"
  SKETCH_DOCUMENTS_DATA="${CMAKE_SOURCE_DIR}/tests/data/documents")
add_dependencies(sketch_cli_annotations_tests sketch3d-cli)
gtest_discover_tests(sketch_cli_annotations_tests PROPERTIES LABELS cli DISCOVERY_TIMEOUT 60)
