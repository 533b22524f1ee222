// SPDX-License-Identifier: BSD-3-Clause
// libFuzzer target: arbitrary bytes as a report descriptor. Parsing and building the pen map
// either succeed or throw a TabletError; then all-zero and all-one reports of every pen report
// size decode without reading out of bounds.
#include <cstdint>
#include <vector>

#include "fuzz_common.h"
#include "sketch/tablet/hid_descriptor.h"
#include "sketch/tablet/pen_fields.h"
#include "sketch/tablet/report_decoder.h"

using namespace sketch::tablet;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  ReportDescriptor d;
  try {
    d = parse_report_descriptor(std::span(data, size));
  } catch (const TabletError&) {
    return 0;
  }
  for (const HidField& f : d.fields) {
    FUZZ_CHECK(f.bit_end() <= DescriptorLimits{}.max_report_bits);
    FUZZ_CHECK(f.collection < int(d.collections.size()));
  }
  PenFieldMap map;
  try {
    map = build_pen_field_map(d);
  } catch (const NoPenCollectionError&) {
    return 0;
  }
  (void)describe(map);
  const ReportDecoder decoder(map);
  for (const PenReportLayout& l : map.reports) {
    FUZZ_CHECK(l.x.present() && l.y.present());
    for (std::uint8_t fill : {0x00, 0xFF}) {
      std::vector<std::uint8_t> report(l.report_bytes, fill);
      if (report.empty()) continue;
      if (map.uses_report_ids) report[0] = l.report_id;
      const auto r = decoder.decode(report, 0);
      FUZZ_CHECK(r.has_value());
      FUZZ_CHECK(r->u >= 0 && r->u <= 1 && r->v >= 0 && r->v <= 1);
      FUZZ_CHECK(r->pressure >= 0 && r->pressure <= 1);
      FUZZ_CHECK(r->tilt_x >= -90 && r->tilt_x <= 90);
      // One byte short must be a clean error.
      report.pop_back();
      try {
        decoder.decode(report, 0);
        FUZZ_CHECK(report.size() >= decoder.map().input_size(l.report_id));
      } catch (const HidReportError&) {
      }
    }
  }
  return 0;
}
