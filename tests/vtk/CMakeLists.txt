# SPDX-License-Identifier: GPL-3.0-or-later
# Checks of the camera contract and of closest hits against VTK itself.
find_package(VTK 9.1 REQUIRED COMPONENTS
  CommonCore FiltersSources IOGeometry IOPLY RenderingCore RenderingOpenGL2 InteractionStyle)
add_executable(sketch_vtk_tests camera_vs_vtk_test.cpp obj_vs_vtk_test.cpp ply_vs_vtk_test.cpp
  stl_vs_vtk_test.cpp vtk_cancel_test.cpp)
target_link_libraries(sketch_vtk_tests PRIVATE sketch_vtk GTest::gtest_main
  VTK::FiltersSources VTK::IOGeometry VTK::IOPLY VTK::RenderingCore VTK::RenderingOpenGL2 VTK::InteractionStyle)
vtk_module_autoinit(TARGETS sketch_vtk_tests MODULES VTK::RenderingOpenGL2 VTK::InteractionStyle)
gtest_discover_tests(sketch_vtk_tests PROPERTIES LABELS vtk DISCOVERY_TIMEOUT 60)
target_compile_definitions(sketch_vtk_tests PRIVATE
  SKETCH_CGAL_MESH_DIR="${SKETCH_CGAL_MESH_DIR}" SKETCH_TEST_DATA="${CMAKE_SOURCE_DIR}/tests/data"
  SKETCH_SAMPLE_DIR="${CMAKE_SOURCE_DIR}/resources/sample")
