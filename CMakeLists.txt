# SPDX-License-Identifier: GPL-3.0-or-later
cmake_minimum_required(VERSION 3.22)
project(sketch3d VERSION 0.1.0 LANGUAGES C CXX)

option(SKETCH_BUILD_APP "Build the sketch3d app and sketch3d-cli (needs VTK, Qt for the app)" ON)
option(SKETCH_BUILD_TESTS "Build the tests" ON)
option(SKETCH_BUILD_BENCH "Build the benchmarks (Google Benchmark; Embree and CGAL optional)" ON)
option(SKETCH_BUILD_VALIDATION "Build the CGAL validation tests" ON)
option(SKETCH_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

find_program(SKETCH_CCACHE ccache)
if(SKETCH_CCACHE)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${SKETCH_CCACHE})
  set(CMAKE_C_COMPILER_LAUNCHER ${SKETCH_CCACHE})
endif()

if(SKETCH_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

add_subdirectory(libsketch)
add_subdirectory(tools/ray_sets)  # rays shared by the bench, micro-benchmarks and validation
if(SKETCH_BUILD_APP)
  add_subdirectory(app)
endif()
if(SKETCH_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
