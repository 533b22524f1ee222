# SPDX-License-Identifier: BSD-3-Clause
# Editing drawn curves: knots moved on the surface, paths made again from the edited curve.
add_executable(sketch_editing_tests
  knot_editing_test.cpp
)
target_link_libraries(sketch_editing_tests PRIVATE sketch::sketch GTest::gtest_main)
gtest_discover_tests(sketch_editing_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)
