# SPDX-License-Identifier: GPL-3.0-or-later
# Test doubles shared by the unit and app tests (never installed, never in libsketch's API).
add_library(sketch_test_support STATIC recording_device.cpp)
target_include_directories(sketch_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sketch_test_support PUBLIC sketch::sketch)
