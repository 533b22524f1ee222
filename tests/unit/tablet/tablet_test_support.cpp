#include "tablet_test_support.h"

#include <cmath>
#include <numbers>
#include <sstream>

#include "sketch/tablet/report_encoder.h"

namespace sketch::tablet::test {

std::vector<std::uint8_t> hex_bytes(const std::string& hex) {
  std::istringstream in(hex);
  std::vector<std::uint8_t> out;
  std::string t;
  while (in >> t)
    out.push_back(std::uint8_t(std::stoul(t, nullptr, 16)));
  return out;
}

std::vector<TabletReport> synthetic_path(const PenReportLayout& layout, int n) {
  std::vector<TabletReport> path;
  for (int i = 0; i < n; ++i) {
    const double s = double(i) / (n - 1);  // 0..1 along the path
    TabletReport r;
    r.report_id = layout.report_id;
    r.kind = layout.kind;
    r.time = i * 0.005;
    r.u = 0.5 + 0.45 * std::sin(2 * std::numbers::pi * s * 3);
    r.v = 0.5 + 0.45 * std::sin(2 * std::numbers::pi * s * 2 + 0.3);
    r.in_range = i >= 5 && i < n - 5;
    r.tip = i >= 20 && i < n - 20;
    r.pressure = r.tip ? 0.5 - 0.5 * std::cos(2 * std::numbers::pi * s) : 0.0;
    r.tilt_x = 50 * std::cos(2 * std::numbers::pi * s);
    r.tilt_y = -40 + 80 * s;
    r.barrel = (i / 37) % 3 == 1;
    r.eraser = (i / 53) % 4 == 2;
    r.invert = (i / 61) % 5 == 3;
    r.secondary_barrel = false;
    r.raw = quantise(layout, r);
    path.push_back(r);
  }
  return path;
}

std::vector<std::string> synthetic_sources() {
  return {"huion_hs610_256c_006d.hid",
          "huion_kamvas_pro_19_256c_006b.hid",
          "ugee_m708_v2_28bd_0907.hid",
          "wacom_one_ctc4110wl_android_0531_0104.hid",
          "xppen_artist_16_pro_28bd_900a.hid",
          "xppen_artist_pro_16_28bd_094b.hid",
          "xppen_artist_pro_16_gen2_28bd_095b.hid"};
}

std::string synthetic_name(const std::string& source_file) {
  return "synthetic/" + source_file.substr(0, source_file.size() - 4) + "_lissajous.hid";
}

HidRecording synthetic_recording(const HidRecording& source, const std::string& source_file) {
  const PenFieldMap map = pen_map(source);
  const PenReportLayout* pen = &map.reports.front();
  for (const PenReportLayout& l : map.reports)
    if (l.kind == DigitizerKind::pen) {
      pen = &l;
      break;
    }
  const PenReportLayout& layout = *pen;
  HidRecording rec;
  rec.name = source.name;
  rec.bus = source.bus;
  rec.vendor_id = source.vendor_id;
  rec.product_id = source.product_id;
  rec.descriptor = source.descriptor;
  rec.comments = {
      " synthetic recording made by sketch3d's report encoder (tests/unit/tablet)",
      " descriptor copied from " + source_file + " (see ../SOURCES.md for its origin)",
      " path: Lissajous u = 0.5 + 0.45 sin(6 pi s), v = 0.5 + 0.45 sin(4 pi s + 0.3), 400 reports",
      " 5 ms apart; in range from report 5, tip down from report 20; buttons toggled"};
  for (const TabletReport& r : synthetic_path(layout, 400)) {
    HidEvent e;
    e.time_us = std::llround(r.time * 1e6);
    e.data = encode_report(map, layout, r);
    rec.events.push_back(std::move(e));
  }
  return rec;
}

}  // namespace sketch::tablet::test
