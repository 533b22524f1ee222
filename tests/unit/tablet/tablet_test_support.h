// SPDX-License-Identifier: BSD-3-Clause
// Helpers shared by the tablet tests: the data directory, loading recordings, decoding them.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "sketch/tablet/hid_recording.h"
#include "sketch/tablet/pen_fields.h"
#include "sketch/tablet/report_decoder.h"

namespace sketch::tablet::test {

inline std::string hid_data(const std::string& name) {
  return std::string(SKETCH_TEST_DATA) + "/hid/" + name;
}

inline HidRecording load(const std::string& name) {
  return read_hid_recording_file(hid_data(name));
}

inline PenFieldMap pen_map(const HidRecording& r) {
  return build_pen_field_map(parse_report_descriptor(r.descriptor));
}

/// Every pen/touch report of the recording, decoded, in file order.
inline std::vector<TabletReport> decode_all(const HidRecording& rec) {
  const ReportDecoder decoder(pen_map(rec));
  std::vector<TabletReport> out;
  for (const HidEvent& e : rec.events)
    if (auto r = decoder.decode(e.data, e.seconds())) out.push_back(*r);
  return out;
}

/// The bytes of a descriptor written as hex ("05 0d 09 02 ...").
std::vector<std::uint8_t> hex_bytes(const std::string& hex);

/// A field of a pen input report: where the descriptor puts it and its logical range. `bit`
/// counts from the first byte after the report ID; -1: the report has no such field.
struct HandField {
  int bit = -1;
  int size = 0;
  std::int64_t min = 0, max = 0;
};

/// The pen input report of one of our tablets, written down by hand from its descriptor's items
/// (tests/data/hid/SOURCES.md, "What each descriptor declares"), not from libsketch's parser.
struct HandLayout {
  std::uint8_t report_id = 0;
  std::size_t bytes = 0;                                               ///< with the ID byte
  int tip = -1, barrel = -1, eraser = -1, invert = -1, in_range = -1;  ///< switch bits
  HandField x, y, pressure, tilt_x, tilt_y;
};

/// The hand-written layout of the pen report synthetic recordings use for `source_file` (one
/// of synthetic_sources()).
const HandLayout& hand_layout(const std::string& source_file);
/// The report for pen state `s` packed by hand: HID fields little-endian from the low bit,
/// signed values in two's complement; a normalised value t (u, v, pressure; clamped to 0..1)
/// becomes min + t (max - min) rounded to the nearest integer, a tilt in degrees the nearest
/// logical value (the logical unit of every tilt here is one degree); every other bit 0. A
/// repeated usage (the HS610's Invert, the Kamvas' Eraser) is written in its first place.
std::vector<std::uint8_t> hand_pack(const HandLayout& l, const TabletReport& s);
/// The bits of `l`'s fields (and the ID byte) set, all others clear.
std::vector<std::uint8_t> hand_mask(const HandLayout& l);

/// The synthetic pen path used for our own recordings: `n` states at 5 ms steps, hovering in,
/// drawing a Lissajous figure with a pressure ramp and a tilt sweep, buttons toggled, leaving.
std::vector<TabletReport> synthetic_path(const PenReportLayout& layout, int n);
/// A recording of that path through `source`'s descriptor (name, IDs copied), its reports packed
/// by hand_pack (not by libsketch's encoder, which the tests compare with it).
HidRecording synthetic_recording(const HidRecording& source, const std::string& source_file);
/// The descriptors we make synthetic recordings for (all that have a pen collection).
std::vector<std::string> synthetic_sources();
std::string synthetic_name(const std::string& source_file);

}  // namespace sketch::tablet::test
