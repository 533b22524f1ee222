// SPDX-License-Identifier: BSD-3-Clause
// libFuzzer target: [u16 descriptor length][descriptor][u8 length, report]... Every report
// either decodes or throws HidReportError; a decoded report re-encodes to raw values that
// decode the same (the encoder is the decoder's inverse).
#include <cstdint>
#include <vector>

#include "fuzz_common.h"
#include "sketch/tablet/hid_descriptor.h"
#include "sketch/tablet/pen_fields.h"
#include "sketch/tablet/report_decoder.h"
#include "sketch/tablet/report_encoder.h"

using namespace sketch::tablet;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 2) return 0;
  const std::size_t len = std::min<std::size_t>(data[0] | (data[1] << 8), size - 2);
  PenFieldMap map;
  try {
    map = build_pen_field_map(parse_report_descriptor(std::span(data + 2, len)));
  } catch (const TabletError&) {
    return 0;
  }
  const ReportDecoder decoder(map);
  std::size_t pos = 2 + len;
  while (pos < size) {
    const std::size_t n = std::min<std::size_t>(data[pos], size - pos - 1);
    const std::span<const std::uint8_t> report(data + pos + 1, n);
    pos += 1 + n;
    std::optional<TabletReport> r;
    try {
      r = decoder.decode(report, 0);
    } catch (const HidReportError&) {
      continue;
    }
    if (!r) continue;
    const PenReportLayout* l = map.find(r->report_id);
    FUZZ_CHECK(l != nullptr);
    const std::vector<std::uint8_t> again = encode_report(map, *l, *r);
    const auto back = decoder.decode(again, 0);
    FUZZ_CHECK(back.has_value());
    FUZZ_CHECK(back->raw == r->raw);
    FUZZ_CHECK(back->tip == r->tip && back->in_range == r->in_range);
    FUZZ_CHECK(back->eraser == r->eraser && back->barrel == r->barrel);
    FUZZ_CHECK(back->u == r->u && back->v == r->v && back->pressure == r->pressure);
  }
  return 0;
}
