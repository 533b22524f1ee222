# SPDX-License-Identifier: GPL-3.0-or-later
# The VTK side: mesh loading/adapters shared by the CLI and (later) the Qt app.
find_package(VTK 9.1 REQUIRED COMPONENTS
  CommonCore CommonDataModel FiltersGeometry IOGeometry IOLegacy IOPLY IOXML)

# The vtkPolyData adapter the ParaView plugin shares, built against this VTK.
add_subdirectory(${PROJECT_SOURCE_DIR}/adapters/vtk ${CMAKE_CURRENT_BINARY_DIR}/adapters-vtk)

add_library(sketch_vtk STATIC
  common/mesh_loader.cpp
)
target_include_directories(sketch_vtk PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sketch_vtk PUBLIC sketch::sketch sketch::vtk_adapter
  VTK::CommonCore VTK::CommonDataModel VTK::FiltersGeometry VTK::IOGeometry VTK::IOLegacy
  VTK::IOPLY VTK::IOXML)

# Pen tablets through hidapi's hidraw backend (pkg-config only, no CMake config in Debian).
find_package(PkgConfig REQUIRED)
pkg_check_modules(HIDAPI REQUIRED IMPORTED_TARGET hidapi-hidraw)
add_library(sketch_hidapi STATIC common/hidapi_device.cpp)
target_include_directories(sketch_hidapi PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sketch_hidapi PUBLIC sketch::sketch PRIVATE PkgConfig::HIDAPI)

# Exact geodesics (CGAL, GPL): `sketch3d-cli geodesic`.
add_subdirectory(geodesic)

add_executable(sketch3d-cli
  cli/main.cpp
  cli/arguments.cpp
  cli/distance_command.cpp
  cli/edit_command.cpp
  cli/export_command.cpp
  cli/fit_command.cpp
  cli/geodesic_command.cpp
  cli/info_command.cpp
  cli/measure_command.cpp
  cli/hid_command.cpp
  cli/import_command.cpp
  cli/mesh_setup.cpp
  cli/project_command.cpp
  cli/ray_file.cpp
  cli/raycast_command.cpp
  cli/region_command.cpp
  cli/transfer_command.cpp
)
target_link_libraries(sketch3d-cli PRIVATE sketch_vtk sketch_hidapi sketch_geodesic)
install(TARGETS sketch3d-cli RUNTIME DESTINATION bin)

# `sketch3d-cli bench` and `bench-mesh`: the side-by-side benchmark against Embree, CGAL and VTK.
if(SKETCH_BUILD_BENCH)
  add_subdirectory(bench)
  target_link_libraries(sketch3d-cli PRIVATE sketch_bench)
  target_compile_definitions(sketch3d-cli PRIVATE SKETCH_HAVE_BENCH)
endif()

# The desktop app: Qt 5 widgets around a VTK view.
find_package(Qt5 5.15 REQUIRED COMPONENTS Widgets Concurrent)
find_package(VTK 9.1 REQUIRED COMPONENTS
  GUISupportQt RenderingOpenGL2 RenderingCore InteractionStyle InteractionWidgets FiltersCore
  FiltersModeling FiltersSources)
add_library(sketch_gui STATIC
  gui/annotation_commands.cpp
  gui/annotation_import.cpp
  gui/annotations_panel.cpp
  gui/camera_controller.cpp
  gui/closed_curves.cpp
  gui/derived_curves.cpp
  gui/distance_view.cpp
  gui/document_commands.cpp
  gui/document_files.cpp
  gui/geodesic_tool.cpp
  gui/knot_tool.cpp
  gui/landmark_tool.cpp
  gui/landmarks_panel.cpp
  gui/live_preview.cpp
  gui/main_window.cpp
  gui/markup_actors.cpp
  gui/measurements_panel.cpp
  gui/plane_gizmo.cpp
  gui/plane_panel.cpp
  gui/pressure_curve_dialog.cpp
  gui/recovery_document_lock.cpp
  gui/recovery_files.cpp
  gui/recovery_prompt.cpp
  gui/region_actors.cpp
  gui/region_files.cpp
  gui/replay.cpp
  gui/scan_jobs.cpp
  gui/scan_loading.cpp
  gui/scene_actors.cpp
  gui/session.cpp
  gui/sketch_view.cpp
  gui/stroke_tool.cpp
  gui/stroke_style_fields.cpp
  gui/input_settings_dialog.cpp
  gui/tablet_input.cpp
  gui/tablet_input_access.cpp
  gui/tablet_input_link.cpp
  gui/tablet_input_menu.cpp
  gui/tablet_input_pen.cpp
  gui/tablet_input_playback.cpp
  gui/tablet_input_recorder.cpp
)
set_target_properties(sketch_gui PROPERTIES AUTOMOC ON)
target_include_directories(sketch_gui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/gui)
target_link_libraries(sketch_gui PUBLIC sketch_vtk sketch_hidapi sketch_geodesic Qt5::Widgets
  Qt5::Concurrent
  VTK::GUISupportQt VTK::RenderingOpenGL2 VTK::RenderingCore VTK::InteractionStyle
  VTK::InteractionWidgets VTK::FiltersCore VTK::FiltersModeling VTK::FiltersSources)
vtk_module_autoinit(TARGETS sketch_gui MODULES VTK::RenderingOpenGL2 VTK::InteractionStyle
  VTK::GUISupportQt)

add_executable(sketch3d gui/main.cpp)
target_link_libraries(sketch3d PRIVATE sketch_gui)
target_compile_definitions(sketch3d PRIVATE
  SKETCH_SOURCE_RESOURCES="${PROJECT_SOURCE_DIR}/resources")
install(TARGETS sketch3d RUNTIME DESTINATION bin)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/resources/sample DESTINATION share/sketch3d)
