// Helpers shared by the tablet tests: the data directory, loading recordings, decoding them.
#pragma once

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

/// The synthetic pen path used for our own recordings: `n` states at 5 ms steps, hovering in,
/// drawing a Lissajous figure with a pressure ramp and a tilt sweep, buttons toggled, leaving.
std::vector<TabletReport> synthetic_path(const PenReportLayout& layout, int n);
/// A recording of that path encoded through `source`'s descriptor (name, IDs copied).
HidRecording synthetic_recording(const HidRecording& source, const std::string& source_file);
/// The descriptors we make synthetic recordings for (all that have a pen collection).
std::vector<std::string> synthetic_sources();
std::string synthetic_name(const std::string& source_file);

}  // namespace sketch::tablet::test
