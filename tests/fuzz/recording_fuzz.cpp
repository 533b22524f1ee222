// SPDX-License-Identifier: BSD-3-Clause
// libFuzzer target: arbitrary text as a hid-recorder file. Reading either succeeds or throws
// HidRecordingError; a recording that reads writes back to text that reads the same; its
// events decode or throw HidReportError.
#include <cstdint>
#include <sstream>
#include <string>

#include "fuzz_common.h"
#include "sketch/tablet/hid_recording.h"
#include "sketch/tablet/pen_fields.h"
#include "sketch/tablet/report_decoder.h"

using namespace sketch::tablet;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  HidRecording rec;
  try {
    rec = read_hid_recording(in, "fuzz.hid");
  } catch (const HidRecordingError&) {
    return 0;
  }
  std::ostringstream out;
  write_hid_recording(out, rec);
  std::istringstream again(out.str());
  const HidRecording back = read_hid_recording(again, "again.hid");
  FUZZ_CHECK(back.descriptor == rec.descriptor);
  FUZZ_CHECK(back.events.size() == rec.events.size());
  for (std::size_t i = 0; i < rec.events.size(); ++i) {
    FUZZ_CHECK(back.events[i].data == rec.events[i].data);
    FUZZ_CHECK(back.events[i].time_us == rec.events[i].time_us);
  }
  PenFieldMap map;
  try {
    map = build_pen_field_map(parse_report_descriptor(rec.descriptor));
  } catch (const TabletError&) {
    return 0;
  }
  const ReportDecoder decoder(map);
  for (const HidEvent& e : rec.events) {
    try {
      decoder.decode(e.data, e.seconds());
    } catch (const HidReportError&) {
    }
  }
  return 0;
}
