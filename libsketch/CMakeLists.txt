# libsketch: the core. C++20, no Qt, no VTK. Installable: find_package(sketch) -> sketch::sketch.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

add_library(sketch
  src/bbox.cpp
  src/bvh.cpp
  src/bvh_builder.cpp
  src/camera.cpp
  src/mesh.cpp
  src/mesh_bvh.cpp
  src/off_file.cpp
  src/plane.cpp
  src/triangle.cpp
)
add_library(sketch::sketch ALIAS sketch)
target_include_directories(sketch PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(sketch PUBLIC cxx_std_20)
target_compile_options(sketch PRIVATE -Wall -Wextra -Wpedantic)
set_target_properties(sketch PROPERTIES POSITION_INDEPENDENT_CODE ON EXPORT_NAME sketch)

install(TARGETS sketch EXPORT sketchTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/sketch DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT sketchTargets NAMESPACE sketch:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/sketch)
configure_package_config_file(sketchConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/sketchConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/sketch)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/sketchConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/sketchConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/sketchConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/sketch)

# Parts of the core kept in their own folders add their sources to the same library.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/src/tablet/CMakeLists.txt)
  add_subdirectory(src/tablet)
endif()
