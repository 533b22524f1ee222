# SPDX-License-Identifier: BSD-3-Clause
# The tablet layer of libsketch: HID descriptors, report decoding, .hid recordings, area
# mapping, pressure curves and the device-independent session. No hidapi, no file or device
# I/O beyond reading/writing .hid streams.
set(SKETCH_TABLET_SOURCES
  ${CMAKE_CURRENT_SOURCE_DIR}/area_mapping.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/hid_descriptor.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/hid_recording.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/pen_fields.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/pressure_curve.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/recording_header.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/recording_player.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/report_decoder.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/report_encoder.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/tablet_device.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/tablet_session.cpp
)
target_sources(sketch PRIVATE ${SKETCH_TABLET_SOURCES})
# The fuzz targets (tests/fuzz) compile these sources again with -fsanitize=fuzzer.
set_property(GLOBAL PROPERTY SKETCH_TABLET_SOURCES ${SKETCH_TABLET_SOURCES})
