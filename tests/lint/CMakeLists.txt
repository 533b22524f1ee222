# SPDX-License-Identifier: GPL-3.0-or-later
# Checks of the source tree itself, labelled "lint": formatting (.clang-format), clang-tidy
# on libsketch (.clang-tidy, with this build's compile commands), the SPDX licence line of
# every source file (LICENSE), and libsketch's include/ and src/ mirroring each other.
find_program(SKETCH_BASH bash REQUIRED)
add_test(NAME lint_format COMMAND ${SKETCH_BASH} ${CMAKE_SOURCE_DIR}/scripts/check-format.sh
  ${CMAKE_SOURCE_DIR})
add_test(NAME lint_licences COMMAND ${SKETCH_BASH} ${CMAKE_SOURCE_DIR}/scripts/check-licences.sh
  ${CMAKE_SOURCE_DIR})
add_test(NAME lint_layout COMMAND ${SKETCH_BASH} ${CMAKE_SOURCE_DIR}/scripts/check-layout.sh
  ${CMAKE_SOURCE_DIR})
add_test(NAME lint_tidy COMMAND ${SKETCH_BASH} ${CMAKE_SOURCE_DIR}/scripts/check-tidy.sh
  ${CMAKE_BINARY_DIR} ${CMAKE_SOURCE_DIR})
set_tests_properties(lint_format lint_licences lint_layout lint_tidy PROPERTIES LABELS lint)
set_tests_properties(lint_tidy PROPERTIES TIMEOUT 1200)
