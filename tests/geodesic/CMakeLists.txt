# SPDX-License-Identifier: GPL-3.0-or-later
# Exact shortest paths (app/geodesic, GPL through CGAL) and `sketch3d-cli geodesic`.
add_executable(sketch_geodesic_tests distance_field_test.cpp geodesic_test.cpp windowed_path_test.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/../cli/cli_runner.cpp)
target_include_directories(sketch_geodesic_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../cli
  ${CMAKE_CURRENT_SOURCE_DIR}/../unit)
target_link_libraries(sketch_geodesic_tests PRIVATE sketch_geodesic GTest::gtest_main)
target_compile_definitions(sketch_geodesic_tests PRIVATE SKETCH_CLI="$<TARGET_FILE:sketch3d-cli>")
add_dependencies(sketch_geodesic_tests sketch3d-cli)
# The 115k-triangle sphere takes about a minute (CGAL builds the whole sequence tree).
gtest_discover_tests(sketch_geodesic_tests PROPERTIES LABELS cli TIMEOUT 600 DISCOVERY_TIMEOUT 60)
