// SPDX-License-Identifier: BSD-3-Clause
// hid-tools' hid-recorder text format (.hid): captures made with hid-recorder replay here, and
// ours replay with hid-replay.
//
//   # comment                       free text, kept in order
//   D: 0                            device index (only one device, index 0, is supported)
//   N: <name>                       device name
//   P: <phys>                       physical path (optional)
//   R: <len> <hex bytes>            the report descriptor
//   I: <bus> <vendor> <product>     hex, e.g. "I: 3 256c 006d"
//   E: <sec>.<usec> <len> <hex bytes>   one input report, time since the recording began
#pragma once

#include <cstddef>
#include <cstdint>
#include <istream>
#include <ostream>
#include <string>
#include <vector>

#include "sketch/tablet/hid_error.h"

namespace sketch::tablet {

struct HidEvent {
  std::int64_t time_us = 0;  ///< microseconds, exact (the file has six decimals)
  std::vector<std::uint8_t> data;
  std::size_t line = 0;  ///< line in the file it was read from (0 when made in memory)

  double seconds() const { return double(time_us) * 1e-6; }
};

struct HidRecording {
  std::string name;
  std::string phys;
  std::uint32_t bus = 3;  ///< Linux bus number: 3 USB, 5 Bluetooth, 0x18 I2C
  std::uint16_t vendor_id = 0;
  std::uint16_t product_id = 0;
  std::vector<std::uint8_t> descriptor;
  std::size_t descriptor_line = 0;
  std::vector<std::string> comments;  ///< without the leading '#'
  std::vector<HidEvent> events;
};

struct RecordingLimits {
  std::size_t max_descriptor_bytes = 65536;
  std::size_t max_event_bytes = 16384;  ///< Linux's HID_MAX_BUFFER_SIZE
  std::size_t max_line_bytes = 1 << 20;
  std::size_t max_events = 50'000'000;
};

/// Reads a recording. `file` names it in errors, which are HidRecordingError("FILE:LINE: what"):
/// unknown line types, bad hex, a length that does not match the bytes, a second descriptor,
/// events before the descriptor, bad timestamps, a missing descriptor.
HidRecording read_hid_recording(std::istream& in, const std::string& file,
                                const RecordingLimits& limits = {});
HidRecording read_hid_recording_file(const std::string& path, const RecordingLimits& limits = {});

/// Writes the header (comments, N:, P:, R:, I:) and the events, in hid-recorder's layout.
void write_hid_recording(std::ostream& out, const HidRecording& recording);
/// Only the header lines (for streaming a capture: then write_hid_event per report).
void write_hid_header(std::ostream& out, const HidRecording& recording);
void write_hid_event(std::ostream& out, const HidEvent& event);

}  // namespace sketch::tablet
