# SPDX-License-Identifier: GPL-3.0-or-later
# sketch3d-cli project / fit / export as a user runs them, and the VTP export read back by VTK.
add_executable(sketch_cli_strokes_tests strokes_cli_test.cpp georeferenced_test.cpp
  project_bench_test.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/../cli_runner.cpp)
target_include_directories(sketch_cli_strokes_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
find_package(nlohmann_json 3 REQUIRED)  # to read the .mrk.json export back
target_link_libraries(sketch_cli_strokes_tests PRIVATE sketch::sketch nlohmann_json::nlohmann_json
  GTest::gtest_main)
target_compile_definitions(sketch_cli_strokes_tests PRIVATE
  SKETCH_CLI="$<TARGET_FILE:sketch3d-cli>"
  SKETCH_STROKES_DATA="${CMAKE_SOURCE_DIR}/tests/data/strokes"
  SKETCH_CGAL_MESH_DIR="${SKETCH_CGAL_MESH_DIR}")
add_dependencies(sketch_cli_strokes_tests sketch3d-cli)
gtest_discover_tests(sketch_cli_strokes_tests PROPERTIES LABELS cli DISCOVERY_TIMEOUT 60)

find_package(VTK 9.1 REQUIRED COMPONENTS CommonCore CommonDataModel IOXML)
add_executable(sketch_vtp_vtk_tests vtp_vtk_test.cpp)
target_link_libraries(sketch_vtp_vtk_tests PRIVATE sketch::sketch VTK::CommonCore
  VTK::CommonDataModel VTK::IOXML GTest::gtest_main)
gtest_discover_tests(sketch_vtp_vtk_tests PROPERTIES LABELS vtk DISCOVERY_TIMEOUT 60)
