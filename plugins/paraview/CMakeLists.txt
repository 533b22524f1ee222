# SPDX-License-Identifier: GPL-3.0-or-later
# The sketch3d ParaView plugin: its own CMake project against Debian's ParaView 5.11, which ships
# its own VTK 9.2 (libvtk*-pv5.11.so). It compiles libsketch (no VTK) itself, so it never links
# the system VTK 9.1 the app uses. scripts/paraview-test.sh configures, builds and tests it.
cmake_minimum_required(VERSION 3.22)
project(SketchParaView VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
find_program(SKETCH_CCACHE ccache)
if(SKETCH_CCACHE)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${SKETCH_CCACHE})
  set(CMAKE_C_COMPILER_LAUNCHER ${SKETCH_CCACHE})
endif()

# The core first, before ParaView's CMake config adds its own Find modules to the search path.
add_subdirectory(${CMAKE_CURRENT_SOURCE_DIR}/../../libsketch ${CMAKE_CURRENT_BINARY_DIR}/libsketch)

find_package(ParaView 5.11 REQUIRED)
if(NOT PARAVIEW_USE_MPI)
  message(STATUS "sketch3d: this ParaView has no MPI; the plugin works serially only")
endif()
# The vtkPolyData adapter the app uses too, compiled here against ParaView's VTK.
add_subdirectory(${CMAKE_CURRENT_SOURCE_DIR}/../../adapters/vtk ${CMAKE_CURRENT_BINARY_DIR}/adapters-vtk)
# libsketch's stroke defaults, for Sketch.xml's default_values (SketchFilters/Sketch.xml.in).
include(${CMAKE_CURRENT_SOURCE_DIR}/cmake/SketchStrokeDefaults.cmake)
sketch_stroke_defaults()

include(GNUInstallDirs)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(BUILD_SHARED_LIBS ON)

paraview_plugin_scan(
  PLUGIN_FILES "${CMAKE_CURRENT_SOURCE_DIR}/Plugin/paraview.plugin"
  PROVIDES_PLUGINS plugins
  ENABLE_BY_DEFAULT ON)
paraview_plugin_build(PLUGINS ${plugins})
