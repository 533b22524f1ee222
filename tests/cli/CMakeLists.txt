# SPDX-License-Identifier: GPL-3.0-or-later
# sketch3d-cli run as a user runs it: real files, real exit codes, real messages.
add_executable(sketch_cli_tests cli_test.cpp cli_runner.cpp transfer_cli_test.cpp)
target_link_libraries(sketch_cli_tests PRIVATE sketch::sketch GTest::gtest_main)
target_compile_definitions(sketch_cli_tests PRIVATE
  SKETCH_CLI="$<TARGET_FILE:sketch3d-cli>"
  SKETCH_CGAL_MESH_DIR="${SKETCH_CGAL_MESH_DIR}")
add_dependencies(sketch_cli_tests sketch3d-cli)
gtest_discover_tests(sketch_cli_tests PROPERTIES LABELS cli DISCOVERY_TIMEOUT 60)

# sketch3d-cli hid: replaying real tablets' recordings, and bad files.
add_test(NAME cli_hid COMMAND ${CMAKE_COMMAND} -DCLI=$<TARGET_FILE:sketch3d-cli>
  -DDATA=${CMAKE_SOURCE_DIR}/tests/data/hid -DWORK=${CMAKE_CURRENT_BINARY_DIR}/hid_work
  -P ${CMAKE_CURRENT_SOURCE_DIR}/hid/hid_cli_test.cmake)
set_tests_properties(cli_hid PROPERTIES LABELS cli TIMEOUT 120)
