# The VTK side: mesh loading/adapters shared by the CLI and (later) the Qt app.
find_package(VTK 9.1 REQUIRED COMPONENTS
  CommonCore CommonDataModel FiltersGeometry IOGeometry IOLegacy IOPLY IOXML)

add_library(sketch_vtk STATIC
  common/mesh_loader.cpp
  common/vtk_mesh_adapter.cpp
)
target_include_directories(sketch_vtk PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sketch_vtk PUBLIC sketch::sketch
  VTK::CommonCore VTK::CommonDataModel VTK::FiltersGeometry VTK::IOGeometry VTK::IOLegacy
  VTK::IOPLY VTK::IOXML)

add_executable(sketch3d-cli
  cli/main.cpp
  cli/arguments.cpp
  cli/info_command.cpp
  cli/mesh_setup.cpp
  cli/ray_file.cpp
  cli/raycast_command.cpp
)
target_link_libraries(sketch3d-cli PRIVATE sketch_vtk)
install(TARGETS sketch3d-cli RUNTIME DESTINATION bin)
