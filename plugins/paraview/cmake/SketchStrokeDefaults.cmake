# SPDX-License-Identifier: GPL-3.0-or-later
# sketch_stroke_defaults(): sets SKETCH_DEFAULT_<NAME> (TOLERANCE_PX, WIDTH_PX, ...) to
# libsketch's defaults of a new stroke by compiling and running stroke_defaults.cpp against
# libsketch's headers. CMake runs again when stroke.h or exports.h changes.
function(sketch_stroke_defaults)
  set(include "${CMAKE_CURRENT_FUNCTION_LIST_DIR}/../../../libsketch/include")
  get_filename_component(include "${include}" ABSOLUTE)
  try_run(run_result compile_result
    "${CMAKE_BINARY_DIR}/stroke-defaults"
    "${CMAKE_CURRENT_FUNCTION_LIST_DIR}/stroke_defaults.cpp"
    CMAKE_FLAGS "-DINCLUDE_DIRECTORIES=${include}"
    CXX_STANDARD 20
    CXX_STANDARD_REQUIRED ON
    COMPILE_OUTPUT_VARIABLE compile_output
    RUN_OUTPUT_VARIABLE run_output)
  if(NOT compile_result OR NOT run_result EQUAL 0)
    message(FATAL_ERROR "sketch3d: could not read libsketch's stroke defaults:\n"
      "${compile_output}\n${run_output}")
  endif()
  file(WRITE "${CMAKE_BINARY_DIR}/stroke-defaults/defaults.cmake" "${run_output}")
  include("${CMAKE_BINARY_DIR}/stroke-defaults/defaults.cmake")
  string(REGEX MATCHALL "SKETCH_DEFAULT_[A-Z_]+" names "${run_output}")
  foreach(name IN LISTS names)
    set(${name} "${${name}}" PARENT_SCOPE)
  endforeach()
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
    "${include}/sketch/strokes/stroke.h" "${include}/sketch/document/exports.h"
    "${CMAKE_CURRENT_FUNCTION_LIST_DIR}/stroke_defaults.cpp")
endfunction()
