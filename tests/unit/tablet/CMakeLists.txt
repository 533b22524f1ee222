# SPDX-License-Identifier: BSD-3-Clause
add_executable(sketch_tablet_tests
  area_mapping_test.cpp
  descriptor_summary_test.cpp
  hid_descriptor_test.cpp
  hid_recording_test.cpp
  pressure_curve_test.cpp
  real_tablets_test.cpp
  recording_header_test.cpp
  recording_player_test.cpp
  report_codec_test.cpp
  tablet_session_test.cpp
  tablet_test_support.cpp
)
target_link_libraries(sketch_tablet_tests PRIVATE sketch::sketch sketch_test_support
  GTest::gtest_main)
target_compile_definitions(sketch_tablet_tests PRIVATE
  SKETCH_TEST_DATA="${CMAKE_SOURCE_DIR}/tests/data")
gtest_discover_tests(sketch_tablet_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)
