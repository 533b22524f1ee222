// SPDX-License-Identifier: BSD-3-Clause
// The nine real tablets of tests/data/hid: field maps and recorded events against the facts
// tests/data/hid/SOURCES.md lists for each descriptor.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>

#include "sketch/tablet/area_mapping.h"
#include "tablet_test_support.h"

namespace sketch::tablet::test {
namespace {

struct Expect {
  std::uint32_t bit, size;
  std::int64_t lmin, lmax, pmin = 0, pmax = 0;
  std::uint32_t unit = 0;
  int exponent = 0;
};

void expect_field(const PenField& f, const Expect& e, const char* what) {
  SCOPED_TRACE(what);
  ASSERT_TRUE(f.present());
  EXPECT_EQ(f.bit_offset, e.bit);
  EXPECT_EQ(f.bit_size, e.size);
  EXPECT_EQ(f.logical_min, e.lmin);
  EXPECT_EQ(f.logical_max, e.lmax);
  EXPECT_EQ(f.physical_min, e.pmin);
  EXPECT_EQ(f.physical_max, e.pmax);
  EXPECT_EQ(f.unit.code, e.unit);
  EXPECT_EQ(f.unit.exponent, e.exponent);
}

void expect_bit(const PenField& f, std::uint32_t bit, const char* what) {
  SCOPED_TRACE(what);
  ASSERT_TRUE(f.present());
  EXPECT_EQ(f.bit_offset, bit);
  EXPECT_EQ(f.bit_size, 1u);
}

struct Stats {
  std::size_t n = 0, eraser = 0, barrel = 0, out_of_range = 0, tip = 0;
  std::map<std::uint8_t, std::size_t> ids;
  RawPenValues lo, hi;
};

Stats stats(const std::vector<TabletReport>& reports) {
  Stats s;
  bool first = true;
  for (const TabletReport& r : reports) {
    ++s.n;
    ++s.ids[r.report_id];
    s.eraser += r.eraser;
    s.barrel += r.barrel;
    s.tip += r.tip;
    s.out_of_range += !r.in_range;
    auto upd = [&](std::int64_t v, std::int64_t& lo, std::int64_t& hi) {
      lo = first ? v : std::min(lo, v);
      hi = first ? v : std::max(hi, v);
    };
    upd(r.raw.x, s.lo.x, s.hi.x);
    upd(r.raw.y, s.lo.y, s.hi.y);
    upd(r.raw.pressure, s.lo.pressure, s.hi.pressure);
    upd(r.raw.tilt_x, s.lo.tilt_x, s.hi.tilt_x);
    upd(r.raw.tilt_y, s.lo.tilt_y, s.hi.tilt_y);
    first = false;
  }
  return s;
}

TEST(RealTablets, HuionHS610FieldMap) {
  const HidRecording rec = load("huion_hs610_256c_006d.hid");
  EXPECT_EQ(rec.descriptor.size(), 93u);
  const PenFieldMap map = pen_map(rec);
  ASSERT_EQ(map.reports.size(), 1u);
  const PenReportLayout& r = map.reports[0];
  EXPECT_EQ(r.report_id, 10);
  EXPECT_EQ(r.report_bytes, 10u);
  EXPECT_EQ(r.kind, DigitizerKind::pen);
  EXPECT_EQ(r.application, usages::pen);
  expect_bit(r.tip, 0, "tip");
  expect_bit(r.barrel, 1, "barrel");
  expect_bit(r.eraser, 2, "eraser");
  expect_bit(r.invert, 3, "invert");
  expect_bit(r.in_range, 6, "in range");
  EXPECT_FALSE(r.secondary_barrel.present());
  expect_field(r.x, {8, 16, 0, 32767, 0, 2048, 0x33, -3}, "x");
  expect_field(r.y, {24, 16, 0, 32767, 0, 2048, 0x33, -3}, "y");
  // The physical and unit globals are inherited by pressure and tilt.
  expect_field(r.pressure, {40, 16, 0, 8191, 0, 2048, 0x33, -3}, "pressure");
  expect_field(r.tilt_x, {56, 8, -127, 127, 0, 2048, 0x33, -3}, "tilt x");
  expect_field(r.tilt_y, {64, 8, -127, 127, 0, 2048, 0x33, -3}, "tilt y");
  EXPECT_TRUE(r.tilt_x.is_signed());
  EXPECT_FALSE(r.x.unit.to_millimetres());  // inch^3 is no length: the placeholder is ignored

  // Report Count 6 against 4 usages: bits 4-5 repeat Invert.
  const ReportDescriptor d = parse_report_descriptor(rec.descriptor);
  const auto it = std::find_if(d.fields.begin(), d.fields.end(),
                               [](const HidField& f) { return f.count == 6; });
  ASSERT_NE(it, d.fields.end());
  EXPECT_EQ(it->usages.size(), 4u);
  EXPECT_EQ(it->element_usage(4), usages::invert);
  EXPECT_EQ(it->element_usage(5), usages::invert);
}

TEST(RealTablets, HuionHS610Events) {
  const HidRecording rec = load("huion_hs610_256c_006d.hid");
  EXPECT_EQ(rec.name, "HUION Huion Tablet");
  EXPECT_EQ(rec.vendor_id, 0x256c);
  EXPECT_EQ(rec.product_id, 0x006d);
  ASSERT_EQ(rec.events.size(), 10538u);
  const std::vector<TabletReport> reports = decode_all(rec);
  const Stats s = stats(reports);
  EXPECT_EQ(s.n, 10538u);
  EXPECT_EQ(s.ids.size(), 1u);
  EXPECT_EQ(s.ids.count(10), 1u);
  EXPECT_EQ(s.lo.x, 0);
  EXPECT_EQ(s.hi.x, 32767);
  EXPECT_EQ(s.lo.y, 0);
  EXPECT_EQ(s.hi.y, 32767);
  EXPECT_EQ(s.lo.pressure, 0);
  EXPECT_EQ(s.hi.pressure, 8191);
  EXPECT_EQ(s.lo.tilt_x, -60);
  EXPECT_EQ(s.hi.tilt_x, 120);  // the one glitch
  EXPECT_EQ(s.lo.tilt_y, -60);
  EXPECT_EQ(s.hi.tilt_y, 60);
  EXPECT_EQ(std::count_if(reports.begin(), reports.end(),
                          [](const TabletReport& r) { return r.raw.tilt_x > 60; }),
            1);
  EXPECT_EQ(s.eraser, 45u);  // the second barrel button
  EXPECT_EQ(s.barrel, 29u);
  // SOURCES.md says 14; the file has 9 reports with flags 0x00 (see the erratum there).
  EXPECT_EQ(s.out_of_range, 9u);
  // Tilt in degrees, logical = degrees (no angle unit); the 120 glitch clamps to 90.
  double max_tilt = 0;
  for (const TabletReport& r : reports)
    max_tilt = std::max(max_tilt, r.tilt_x);
  EXPECT_DOUBLE_EQ(max_tilt, 90.0);
  EXPECT_DOUBLE_EQ(reports.front().u, double(reports.front().raw.x) / 32767.0);
}

TEST(RealTablets, HuionKamvasPro19PenAndTouch) {
  const HidRecording rec = load("huion_kamvas_pro_19_256c_006b.hid");
  EXPECT_EQ(rec.descriptor.size(), 328u);
  EXPECT_TRUE(rec.events.empty());
  const PenFieldMap map = pen_map(rec);
  ASSERT_EQ(map.reports.size(), 2u);
  const PenReportLayout* pen = map.find(10);
  const PenReportLayout* touch = map.find(4);
  ASSERT_TRUE(pen && touch);
  EXPECT_EQ(pen->kind, DigitizerKind::pen);
  EXPECT_EQ(pen->report_bytes, 10u);
  expect_bit(pen->tip, 0, "tip");
  expect_bit(pen->barrel, 1, "barrel");
  expect_bit(pen->invert, 3, "invert");
  expect_bit(pen->eraser, 4, "eraser (first of the two)");
  expect_bit(pen->in_range, 6, "in range");
  expect_field(pen->x, {8, 16, 0, 32767, 0, 2048, 0x33, -3}, "x");
  expect_field(pen->pressure, {40, 16, 0, 16383, 0, 2048, 0x33, -3}, "pressure");
  expect_field(pen->tilt_x, {56, 8, -90, 90, 0, 2048, 0x33, -3}, "tilt x");

  EXPECT_EQ(touch->kind, DigitizerKind::touch);
  EXPECT_EQ(touch->application, usages::touch_screen);
  EXPECT_EQ(touch->report_bytes, 28u);
  expect_bit(touch->tip, 6, "touch tip (after the 6-bit contact ID)");
  EXPECT_FALSE(touch->in_range.present());
  expect_field(touch->x, {8, 16, 0, 32767, 0, 3093, 0x11, -2}, "touch x");
  expect_field(touch->y, {24, 16, 0, 32767, 0, 1739, 0x11, -2}, "touch y");
  expect_field(touch->pressure, {40, 16, 0, 8191, 0, 1739, 0x11, -2}, "touch pressure");
  EXPECT_NEAR(*touch->x.unit.to_millimetres() * 3093, 309.3, 1e-9);
  EXPECT_NEAR(tablet_aspect(*touch), 3093.0 / 1739.0, 1e-12);

  const ReportDescriptor d = parse_report_descriptor(rec.descriptor);
  EXPECT_EQ(d.report_bytes(ReportKind::feature, 5), 2u);
  EXPECT_EQ(d.report_bytes(ReportKind::feature, 6), 257u);
  // The second contact's X sits at bit 64 (after contact 1's 56 bits and 8 bits).
  int xs = 0;
  for (const HidField& f : d.fields)
    if (f.report_id == 4 && f.element_usage(0) == usages::x) {
      EXPECT_EQ(f.bit_offset, xs == 0 ? 8u : 64u);
      ++xs;
    }
  EXPECT_EQ(xs, 2);
}

TEST(RealTablets, UgeeM708v2) {
  const HidRecording rec = load("ugee_m708_v2_28bd_0907.hid");
  EXPECT_EQ(rec.descriptor.size(), 245u);
  const PenFieldMap map = pen_map(rec);
  ASSERT_EQ(map.reports.size(), 2u);
  for (std::uint8_t id : {7, 8}) {
    const PenReportLayout* r = map.find(id);
    ASSERT_TRUE(r);
    EXPECT_EQ(r->report_bytes, 10u);
    expect_bit(r->tip, 0, "tip");
    expect_bit(r->barrel, 1, "barrel");
    expect_bit(r->eraser, 2, "eraser");
    expect_bit(r->in_range, 5, "in range");
    EXPECT_FALSE(r->invert.present());
    expect_field(r->x, {8, 16, 0, 50794, 0, 9999, 0x13, -3}, "x");
    expect_field(r->y, {24, 16, 0, 30474, 0, 5999, 0x13, -3}, "y");
    // Unit and physical range were Pushed before X and Popped after Y: pressure has none.
    expect_field(r->pressure, {40, 16, 0, 8191}, "pressure");
    expect_field(r->tilt_x, {56, 8, -127, 127}, "tilt x");
    expect_field(r->tilt_y, {64, 8, -127, 127}, "tilt y");
  }
  EXPECT_EQ(map.find(11), nullptr);    // vendor page 0xFF03
  EXPECT_EQ(map.input_size(11), 64u);  // but declared
  EXPECT_NEAR(tablet_aspect(*map.find(7)), 9999.0 / 5999.0, 1e-12);

  const Stats s = stats(decode_all(rec));
  EXPECT_EQ(s.n, 5661u);
  EXPECT_EQ(s.ids.size(), 1u);
  EXPECT_EQ(s.ids.count(7), 1u);
  EXPECT_EQ(s.lo.x, 17);
  EXPECT_EQ(s.hi.x, 50779);
  EXPECT_EQ(s.lo.y, 13810);
  EXPECT_EQ(s.hi.y, 30460);
  EXPECT_EQ(s.lo.pressure, 0);
  EXPECT_EQ(s.hi.pressure, 8191);
  EXPECT_EQ(s.barrel, 481u);
  EXPECT_EQ(s.eraser, 445u);
  EXPECT_EQ(s.lo.tilt_x, 0);
  EXPECT_EQ(s.hi.tilt_x, 0);
  EXPECT_EQ(s.lo.tilt_y, 0);
  EXPECT_EQ(s.hi.tilt_y, 0);
  EXPECT_EQ(s.out_of_range, 8u);
}

TEST(RealTablets, WacomOneAndroidMode) {
  const HidRecording rec = load("wacom_one_ctc4110wl_android_0531_0104.hid");
  EXPECT_EQ(rec.descriptor.size(), 491u);
  const PenFieldMap map = pen_map(rec);
  ASSERT_EQ(map.reports.size(), 1u);  // 31 mirrors 6 on the vendor page; 254 is System Control
  const PenReportLayout& r = map.reports[0];
  EXPECT_EQ(r.report_id, 6);
  EXPECT_EQ(r.report_bytes, 18u);
  EXPECT_EQ(r.application, usages::digitizer);
  expect_bit(r.tip, 8, "tip");  // after the 8-bit Contact Count
  expect_bit(r.barrel, 9, "barrel");
  expect_bit(r.eraser, 12, "eraser");
  expect_bit(r.invert, 13, "invert");
  expect_bit(r.in_range, 14, "in range");
  expect_field(r.x, {16, 16, 0, 15200, 0, 15200, 0x11, -3}, "x");
  expect_field(r.y, {32, 16, 0, 9500, 0, 9500, 0x11, -3}, "y");
  expect_field(r.pressure, {48, 16, 0, 4095}, "pressure");
  expect_field(r.tilt_x, {64, 16, -90, 90, -90, 90, 0x14, 0}, "tilt x");
  expect_field(r.tilt_y, {80, 16, -90, 90, -90, 90, 0x14, 0}, "tilt y");
  EXPECT_NEAR(*r.x.unit.to_millimetres() * 15200, 152.0, 1e-9);
  EXPECT_NEAR(*r.y.unit.to_millimetres() * 9500, 95.0, 1e-9);
  EXPECT_TRUE(r.tilt_x.unit.is_degree());
  EXPECT_DOUBLE_EQ(tablet_aspect(r), 1.6);
  EXPECT_EQ(map.input_size(31), 18u);
  EXPECT_EQ(map.input_size(254), 2u);
}

TEST(RealTablets, XPPenArtist16Pro) {
  const HidRecording rec = load("xppen_artist_16_pro_28bd_900a.hid");
  EXPECT_EQ(rec.descriptor.size(), 210u);
  const PenFieldMap map = pen_map(rec);
  ASSERT_EQ(map.reports.size(), 2u);
  EXPECT_EQ(map.find(7)->application, usages::pen);
  EXPECT_EQ(map.find(8)->application, usages::digitizer);
  for (std::uint8_t id : {7, 8}) {
    const PenReportLayout& r = *map.find(id);
    EXPECT_EQ(r.report_bytes, 10u);
    expect_bit(r.tip, 0, "tip");
    expect_bit(r.barrel, 1, "barrel");
    expect_bit(r.eraser, 2, "eraser");
    expect_bit(r.in_range, 5, "in range");
    expect_field(r.x, {8, 16, 0, 34419, 0, 13551}, "x (no Unit item)");
    expect_field(r.y, {24, 16, 0, 19461, 0, 7662}, "y");
    expect_field(r.pressure, {40, 16, 0, 8191}, "pressure");
    expect_field(r.tilt_x, {56, 8, -127, 127}, "tilt x");
    EXPECT_TRUE(r.x.null_state && r.y.null_state && r.pressure.null_state);
    EXPECT_FALSE(r.tilt_x.null_state);
  }
  EXPECT_NEAR(tablet_aspect(*map.find(7)), 13551.0 / 7662.0, 1e-12);

  const Stats s = stats(decode_all(rec));
  EXPECT_EQ(s.n, 16081u);
  EXPECT_EQ(s.ids.size(), 1u);
  EXPECT_EQ(s.ids.count(7), 1u);
  EXPECT_EQ(s.lo.x, 112);
  EXPECT_EQ(s.hi.x, 34203);
  EXPECT_EQ(s.lo.y, 18);
  EXPECT_EQ(s.hi.y, 19458);
  EXPECT_EQ(s.lo.pressure, 0);
  EXPECT_EQ(s.hi.pressure, 8191);
  EXPECT_EQ(s.eraser, 1181u);
  EXPECT_EQ(s.lo.tilt_x, 0);  // declared, never sensed
  EXPECT_EQ(s.hi.tilt_x, 0);
  EXPECT_EQ(s.lo.tilt_y, 0);
  EXPECT_EQ(s.hi.tilt_y, 0);
}

TEST(RealTablets, XPPenArtistPro16Gen2) {
  const PenFieldMap map = pen_map(load("xppen_artist_pro_16_gen2_28bd_095b.hid"));
  ASSERT_EQ(map.reports.size(), 1u);
  const PenReportLayout& r = map.reports[0];
  EXPECT_EQ(r.report_id, 7);
  EXPECT_EQ(r.report_bytes, 10u);
  expect_bit(r.tip, 0, "tip");
  expect_bit(r.barrel, 1, "barrel");
  expect_bit(r.eraser, 2, "eraser");
  expect_bit(r.invert, 3, "invert");
  expect_bit(r.in_range, 5, "in range");
  expect_field(r.x, {8, 16, 0, 32767, 0, 13567, 0x13, -3}, "x");
  expect_field(r.y, {24, 16, 0, 32767, 0, 8480, 0x13, -3}, "y");
  expect_field(r.pressure, {40, 16, 0, 16383}, "pressure");
  EXPECT_TRUE(r.pressure.null_state);
  expect_field(r.tilt_y, {64, 8, -127, 127}, "tilt y");
  EXPECT_NEAR(*r.x.unit.to_millimetres() * 13567, 13.567 * 25.4, 1e-9);
}

TEST(RealTablets, XPPenArtistPro16FirstGen) {
  const HidRecording rec = load("xppen_artist_pro_16_28bd_094b.hid");
  EXPECT_EQ(rec.descriptor.size(), 107u);
  EXPECT_EQ(rec.name, "HANVON UGEE Artist Pro 16");
  const PenFieldMap map = pen_map(rec);
  ASSERT_EQ(map.reports.size(), 1u);
  const PenReportLayout& r = map.reports[0];
  expect_bit(r.tip, 0, "tip");
  expect_bit(r.barrel, 1, "barrel");
  expect_bit(r.eraser, 2, "eraser");
  expect_bit(r.invert, 4, "invert (after Tablet Pick)");
  expect_bit(r.in_range, 5, "in range");
  expect_field(r.x, {8, 16, 0, 32767, 0, 13428, 0x13, -3}, "x");
  expect_field(r.y, {24, 16, 0, 32767, 0, 7551, 0x13, -3}, "y");
  expect_field(r.pressure, {40, 16, 0, 8191}, "pressure");
  EXPECT_TRUE(r.pressure.null_state);
}

std::string no_pen_message(const std::string& file) {
  try {
    pen_map(load(file));
  } catch (const NoPenCollectionError& e) {
    return e.what();
  }
  return "";
}

TEST(RealTablets, IntuosSHasNoPenCollectionOnTheDigitizerPage) {
  const std::string msg = no_pen_message("wacom_intuos_s_ctl4100_056a_0374.hid");
  EXPECT_NE(msg.find("no pen collection found"), std::string::npos) << msg;
  EXPECT_NE(msg.find("ff0d:0001"), std::string::npos) << msg;

  // The generic parser still sees the vendor-page pen report.
  const ReportDescriptor d =
      parse_report_descriptor(load("wacom_intuos_s_ctl4100_056a_0374.hid").descriptor);
  EXPECT_EQ(d.report_bytes(ReportKind::input, 16), 27u);
  EXPECT_EQ(d.report_bytes(ReportKind::input, 17), 9u);
  EXPECT_EQ(d.report_bytes(ReportKind::input, 19), 9u);
  EXPECT_EQ(d.report_bytes(ReportKind::input, 172), 192u);
  const auto x = std::find_if(d.fields.begin(), d.fields.end(), [](const HidField& f) {
    return f.report_id == 16 && f.element_usage(0) == make_usage(0xFF0D, 0x130);
  });
  ASSERT_NE(x, d.fields.end());
  EXPECT_EQ(x->bit_offset, 8u);
  EXPECT_EQ(x->bit_size, 24u);
  EXPECT_EQ(x->logical_max, 15200);
  EXPECT_EQ(x->physical_max, 15200);
  EXPECT_TRUE(x->unit.is_centimetre());
  EXPECT_EQ(x->unit.exponent, -3);
}

TEST(RealTablets, IntuosProMIsVendorPageToo) {
  const std::string msg = no_pen_message("wacom_intuos_pro_m_pth660_056a_0357.hid");
  EXPECT_NE(msg.find("no pen collection found"), std::string::npos) << msg;
  EXPECT_NE(msg.find("0001:0002, ff0d:0001"), std::string::npos) << msg;

  const HidRecording rec = load("wacom_intuos_pro_m_pth660_056a_0357.hid");
  EXPECT_EQ(rec.descriptor.size(), 949u);
  const ReportDescriptor d = parse_report_descriptor(rec.descriptor);
  EXPECT_EQ(d.report_bytes(ReportKind::input, 16), 27u);
  auto find = [&](std::uint8_t id, Usage u) {
    return std::find_if(d.fields.begin(), d.fields.end(), [&](const HidField& f) {
      return f.report_id == id && f.kind == ReportKind::input && f.element_usage(0) == u;
    });
  };
  const auto x = find(16, make_usage(0xFF0D, 0x130));
  const auto y = find(16, make_usage(0xFF0D, 0x131));
  const auto p = find(16, make_usage(0xFF0D, 0x30));
  const auto tilt = find(16, make_usage(0xFF0D, 0x3D));
  ASSERT_TRUE(x != d.fields.end() && y != d.fields.end() && p != d.fields.end() &&
              tilt != d.fields.end());
  EXPECT_EQ(x->bit_size, 24u);
  EXPECT_EQ(x->logical_max, 44800);
  EXPECT_NEAR(x->physical_max * *x->unit.to_millimetres(), 224.0, 1e-9);
  EXPECT_EQ(y->logical_max, 29600);
  EXPECT_NEAR(y->physical_max * *y->unit.to_millimetres(), 148.0, 1e-9);
  EXPECT_EQ(p->logical_max, 8191);
  EXPECT_EQ(tilt->logical_min, -64);
  EXPECT_EQ(tilt->logical_max, 63);
  EXPECT_TRUE(tilt->unit.is_degree());
  EXPECT_EQ(tilt->element_usage(1), make_usage(0xFF0D, 0x3E));
  // The mouse collection: relative X/Y, -127..127.
  const auto mx = find(1, usages::x);
  ASSERT_NE(mx, d.fields.end());
  EXPECT_TRUE(mx->is_relative());
  EXPECT_EQ(mx->logical_min, -127);
  EXPECT_EQ(mx->logical_max, 127);
}

}  // namespace
}  // namespace sketch::tablet::test
