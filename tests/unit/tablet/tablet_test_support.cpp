// SPDX-License-Identifier: BSD-3-Clause
#include "tablet_test_support.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <utility>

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

const HandLayout& hand_layout(const std::string& source_file) {
  // Pen report fields by their descriptor items, bit offsets after the report ID byte.
  const HandField x_32767{8, 16, 0, 32767}, y_32767{24, 16, 0, 32767};
  const HandField tilt_x_127{56, 8, -127, 127}, tilt_y_127{64, 8, -127, 127};
  static const std::map<std::string, HandLayout> layouts = {
      // ID 10, 10 bytes: Tip, Barrel, Eraser, Invert x3, In Range, pad; X, Y 0..32767;
      // Tip Pressure 0..8191; X/Y Tilt -127..127.
      {"huion_hs610_256c_006d.hid",
       {.report_id = 10,
        .bytes = 10,
        .tip = 0,
        .barrel = 1,
        .eraser = 2,
        .invert = 3,
        .in_range = 6,
        .x = x_32767,
        .y = y_32767,
        .pressure = {40, 16, 0, 8191},
        .tilt_x = tilt_x_127,
        .tilt_y = tilt_y_127}},
      // ID 10, 10 bytes: Tip, Barrel, Secondary Tip, Invert, Eraser x2, In Range, pad;
      // X, Y 0..32767; Tip Pressure 0..16383; X/Y Tilt -90..90.
      {"huion_kamvas_pro_19_256c_006b.hid",
       {.report_id = 10,
        .bytes = 10,
        .tip = 0,
        .barrel = 1,
        .eraser = 4,
        .invert = 3,
        .in_range = 6,
        .x = x_32767,
        .y = y_32767,
        .pressure = {40, 16, 0, 16383},
        .tilt_x = {56, 8, -90, 90},
        .tilt_y = {64, 8, -90, 90}}},
      // ID 7 (the first of 7 and 8), 10 bytes: Tip, Barrel, Eraser, 2 pad, In Range, 2 pad;
      // X 0..50794, Y 0..30474; Tip Pressure 0..8191; X/Y Tilt -127..127.
      {"ugee_m708_v2_28bd_0907.hid",
       {.report_id = 7,
        .bytes = 10,
        .tip = 0,
        .barrel = 1,
        .eraser = 2,
        .in_range = 5,
        .x = {8, 16, 0, 50794},
        .y = {24, 16, 0, 30474},
        .pressure = {40, 16, 0, 8191},
        .tilt_x = tilt_x_127,
        .tilt_y = tilt_y_127}},
      // ID 6, 18 bytes: Contact Count (8 bits); Tip, Barrel, 2 pad, Eraser, Invert, In Range,
      // pad; X 0..15200, Y 0..9500; Tip Pressure 0..4095; X/Y Tilt 16 bits, -90..90 degrees;
      // then vendor and Scan Time fields.
      {"wacom_one_ctc4110wl_android_0531_0104.hid",
       {.report_id = 6,
        .bytes = 18,
        .tip = 8,
        .barrel = 9,
        .eraser = 12,
        .invert = 13,
        .in_range = 14,
        .x = {16, 16, 0, 15200},
        .y = {32, 16, 0, 9500},
        .pressure = {48, 16, 0, 4095},
        .tilt_x = {64, 16, -90, 90},
        .tilt_y = {80, 16, -90, 90}}},
      // ID 7 (the first of 7 and 8), 10 bytes: Tip, Barrel, Eraser, 2 pad, In Range, 2 pad;
      // X 0..34419, Y 0..19461; Tip Pressure 0..8191; X/Y Tilt -127..127.
      {"xppen_artist_16_pro_28bd_900a.hid",
       {.report_id = 7,
        .bytes = 10,
        .tip = 0,
        .barrel = 1,
        .eraser = 2,
        .in_range = 5,
        .x = {8, 16, 0, 34419},
        .y = {24, 16, 0, 19461},
        .pressure = {40, 16, 0, 8191},
        .tilt_x = tilt_x_127,
        .tilt_y = tilt_y_127}},
      // ID 7, 10 bytes: Tip, Barrel, Eraser, Tablet Pick, Invert, In Range, 2 pad; X, Y
      // 0..32767; Tip Pressure 0..8191; X/Y Tilt -127..127.
      {"xppen_artist_pro_16_28bd_094b.hid",
       {.report_id = 7,
        .bytes = 10,
        .tip = 0,
        .barrel = 1,
        .eraser = 2,
        .invert = 4,
        .in_range = 5,
        .x = x_32767,
        .y = y_32767,
        .pressure = {40, 16, 0, 8191},
        .tilt_x = tilt_x_127,
        .tilt_y = tilt_y_127}},
      // ID 7, 10 bytes: Tip, Barrel, Eraser, Invert, pad, In Range, 2 pad; X, Y 0..32767;
      // Tip Pressure 0..16383; X/Y Tilt -127..127.
      {"xppen_artist_pro_16_gen2_28bd_095b.hid",
       {.report_id = 7,
        .bytes = 10,
        .tip = 0,
        .barrel = 1,
        .eraser = 2,
        .invert = 3,
        .in_range = 5,
        .x = x_32767,
        .y = y_32767,
        .pressure = {40, 16, 0, 16383},
        .tilt_x = tilt_x_127,
        .tilt_y = tilt_y_127}},
  };
  return layouts.at(source_file);
}

namespace {

void put_bits(std::vector<std::uint8_t>& report, int bit, int size, std::uint64_t value) {
  for (int b = 0; b < size; ++b)
    if (value >> b & 1) {
      const int at = 8 + bit + b;  // after the ID byte
      report.at(static_cast<std::size_t>(at / 8)) |= static_cast<std::uint8_t>(1u << (at % 8));
    }
}

void put_value(std::vector<std::uint8_t>& report, const HandField& f, std::int64_t value) {
  if (f.bit < 0) return;
  put_bits(report, f.bit, f.size, static_cast<std::uint64_t>(value));  // two's complement
}

std::int64_t from_normalised(const HandField& f, double t) {
  return f.min + std::llround(std::clamp(t, 0.0, 1.0) * double(f.max - f.min));
}

std::int64_t from_degrees(const HandField& f, double degrees) {
  return std::clamp<std::int64_t>(std::llround(degrees), f.min, f.max);
}

}  // namespace

std::vector<std::uint8_t> hand_pack(const HandLayout& l, const TabletReport& s) {
  std::vector<std::uint8_t> report(l.bytes, 0);
  report[0] = l.report_id;
  const std::pair<int, bool> switches[] = {{l.tip, s.tip},
                                           {l.barrel, s.barrel},
                                           {l.eraser, s.eraser},
                                           {l.invert, s.invert},
                                           {l.in_range, s.in_range}};
  for (const auto& [bit, on] : switches)
    if (bit >= 0 && on) put_bits(report, bit, 1, 1);
  put_value(report, l.x, from_normalised(l.x, s.u));
  put_value(report, l.y, from_normalised(l.y, s.v));
  put_value(report, l.pressure, from_normalised(l.pressure, s.pressure));
  put_value(report, l.tilt_x, from_degrees(l.tilt_x, s.tilt_x));
  put_value(report, l.tilt_y, from_degrees(l.tilt_y, s.tilt_y));
  return report;
}

std::vector<std::uint8_t> hand_mask(const HandLayout& l) {
  std::vector<std::uint8_t> mask(l.bytes, 0);
  mask[0] = 0xff;
  for (const int bit : {l.tip, l.barrel, l.eraser, l.invert, l.in_range})
    if (bit >= 0) put_bits(mask, bit, 1, 1);
  for (const HandField* f : {&l.x, &l.y, &l.pressure, &l.tilt_x, &l.tilt_y})
    if (f->bit >= 0) put_bits(mask, f->bit, f->size, ~0ull);
  return mask;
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
  const HandLayout& hand = hand_layout(source_file);
  const PenReportLayout* layout = map.find(hand.report_id);
  if (!layout)
    throw std::runtime_error(source_file + ": no report " + std::to_string(hand.report_id));
  HidRecording rec;
  rec.name = source.name;
  rec.bus = source.bus;
  rec.vendor_id = source.vendor_id;
  rec.product_id = source.product_id;
  rec.descriptor = source.descriptor;
  rec.comments = {
      " synthetic recording: a known pen path packed by hand from the descriptor's fields",
      " (hand_pack in tests/unit/tablet/tablet_test_support.cpp; libsketch's encoder is checked",
      " against it, it is not used to make this file)",
      " descriptor copied from " + source_file + " (see ../SOURCES.md for its origin)",
      " path: Lissajous u = 0.5 + 0.45 sin(6 pi s), v = 0.5 + 0.45 sin(4 pi s + 0.3), 400 reports",
      " 5 ms apart; in range from report 5, tip down from report 20; buttons toggled"};
  for (const TabletReport& r : synthetic_path(*layout, 400)) {
    HidEvent e;
    e.time_us = std::llround(r.time * 1e6);
    e.data = hand_pack(hand, r);
    rec.events.push_back(std::move(e));
  }
  return rec;
}

}  // namespace sketch::tablet::test
