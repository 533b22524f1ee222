# SPDX-License-Identifier: BSD-3-Clause
# The camera's moves: orbit, pan, dolly, framing a box, the standard views.
add_executable(sketch_camera_tests
  camera_moves_test.cpp
)
target_link_libraries(sketch_camera_tests PRIVATE sketch::sketch GTest::gtest_main)
gtest_discover_tests(sketch_camera_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)
