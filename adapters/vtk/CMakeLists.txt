# SPDX-License-Identifier: GPL-3.0-or-later
# The vtkPolyData <-> sketch::TriangleMesh adapter, one source for the app and the ParaView
# plugin. The caller finds VTK first: the app the system VTK 9.1 (app/CMakeLists.txt), the plugin
# ParaView's own VTK (plugins/paraview/CMakeLists.txt), so each build compiles it against its VTK.
if(NOT TARGET VTK::CommonDataModel)
  message(FATAL_ERROR "adapters/vtk: find VTK (or ParaView) before adding this directory")
endif()
add_library(sketch_vtk_adapter STATIC src/mesh_adapter.cpp)
add_library(sketch::vtk_adapter ALIAS sketch_vtk_adapter)
target_include_directories(sketch_vtk_adapter PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(sketch_vtk_adapter PUBLIC sketch::sketch VTK::CommonCore
  VTK::CommonDataModel)
# The plugin links it into a shared library.
set_target_properties(sketch_vtk_adapter PROPERTIES POSITION_INDEPENDENT_CODE ON)
