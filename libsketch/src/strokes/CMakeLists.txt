# Strokes into 3D curves: the scene of drawing surfaces, projection, resampling, smoothing,
# Bézier fitting, surface attachment, the .sketch.json document and the exports.
# nlohmann-json is header-only and used only inside these sources.
find_package(nlohmann_json 3 REQUIRED)
target_sources(sketch PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/affine_transform.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/bezier.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/camera_json.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/content_hash.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/curve.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/curve_fitting.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/atomic_file.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/document_file.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/document_json.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/csv_export.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/drawn_stroke.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/export_document.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/json_reading.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/markups_export.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/obj_export.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/preserved_json.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/projection.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/resample.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/scene.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/smoothing.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/snap_to_surface.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/stroke.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/vtp_export.cpp
)
# BUILD_INTERFACE: consumers of an installed libsketch never see nlohmann-json (no public
# header includes it), so the installed package does not depend on it.
target_link_libraries(sketch PRIVATE $<BUILD_INTERFACE:nlohmann_json::nlohmann_json>)
