// SPDX-License-Identifier: BSD-3-Clause
// The report decoder and encoder: bit-exact extraction, normalisation rules, hostile reports,
// and our own recordings (known pen paths encoded through the real descriptors) decoded back.
#include <gtest/gtest.h>

#include <fstream>
#include <random>
#include <sstream>

#include "sketch/tablet/report_decoder.h"
#include "sketch/tablet/report_encoder.h"
#include "tablet_test_support.h"

namespace sketch::tablet::test {
namespace {

TEST(Bits, ExtractKnownPatterns) {
  const std::vector<std::uint8_t> d = {0xA5, 0x3C, 0xFF, 0x01};
  EXPECT_EQ(extract_bits(d, 0, 8), 0xA5u);
  EXPECT_EQ(extract_bits(d, 0, 1), 1u);
  EXPECT_EQ(extract_bits(d, 1, 1), 0u);
  EXPECT_EQ(extract_bits(d, 4, 8), 0xCAu);  // high nibble of A5, low nibble of 3C
  EXPECT_EQ(extract_bits(d, 8, 16), 0xFF3Cu);
  EXPECT_EQ(extract_bits(d, 0, 32), 0x01FF3CA5u);
  EXPECT_EQ(extract_bits(d, 31, 1), 0u);
  EXPECT_EQ(extract_bits(d, 24, 1), 1u);
}

TEST(Bits, OutOfBoundsIsAnErrorNotARead) {
  const std::vector<std::uint8_t> d = {0xFF, 0xFF};
  EXPECT_THROW(extract_bits(d, 9, 8), HidReportError);
  EXPECT_THROW(extract_bits(d, 16, 1), HidReportError);
  EXPECT_THROW(extract_bits(d, 0, 0), HidReportError);
  EXPECT_THROW(extract_bits(d, 0, 65), HidReportError);
  EXPECT_THROW(extract_bits({}, 0, 1), HidReportError);
  EXPECT_EQ(extract_bits(d, 8, 8), 0xFFu);
  std::vector<std::uint8_t> w(2);
  EXPECT_THROW(insert_bits(w, 12, 5, 0), HidReportError);
}

TEST(Bits, InsertIsTheInverseOfExtractAndLeavesOtherBits) {
  std::mt19937_64 rng(7);
  for (int i = 0; i < 20000; ++i) {
    std::vector<std::uint8_t> buf(12);
    for (auto& b : buf)
      b = std::uint8_t(rng());
    const std::vector<std::uint8_t> before = buf;
    const std::uint32_t size = 1 + rng() % 64;
    const std::uint64_t offset = rng() % (buf.size() * 8 - size + 1);
    const std::uint64_t mask = size == 64 ? ~0ull : ((1ull << size) - 1);
    const std::uint64_t value = rng() & mask;
    insert_bits(buf, offset, size, value);
    ASSERT_EQ(extract_bits(buf, offset, size), value);
    for (std::uint64_t b = 0; b < buf.size() * 8; ++b) {
      if (b >= offset && b < offset + size) continue;
      ASSERT_EQ(extract_bits(buf, b, 1), extract_bits(before, b, 1)) << "bit " << b;
    }
  }
}

PenField field(std::uint32_t bit, std::uint32_t size, std::int64_t lmin, std::int64_t lmax) {
  PenField f;
  f.bit_offset = bit;
  f.bit_size = size;
  f.logical_min = lmin;
  f.logical_max = lmax;
  return f;
}

TEST(Decode, SignExtensionFollowsTheLogicalMinimum) {
  const std::vector<std::uint8_t> r = {0x07, 0x81, 0xFF};
  EXPECT_EQ(field_value(r, true, field(0, 8, -127, 127)), -127);
  EXPECT_EQ(field_value(r, true, field(0, 8, 0, 255)), 0x81);
  EXPECT_EQ(field_value(r, true, field(8, 8, -127, 127)), -1);
  EXPECT_EQ(field_value(r, false, field(8, 8, -127, 127)), -127);
  EXPECT_EQ(field_value(r, true, field(0, 4, -8, 7)), 1);
  EXPECT_EQ(field_value(r, true, field(4, 4, -8, 7)), -8);
}

TEST(Decode, NormalisationAndTiltRules) {
  const PenField p = field(0, 16, 0, 8191);
  EXPECT_DOUBLE_EQ(normalised(p, 0), 0);
  EXPECT_DOUBLE_EQ(normalised(p, 8191), 1);
  EXPECT_DOUBLE_EQ(normalised(p, 4096), 4096.0 / 8191);
  EXPECT_DOUBLE_EQ(normalised(p, 9000), 1);  // null state / out of range: clamped
  // No angle unit: logical value = degrees, clamped to +-90.
  const PenField t = field(0, 8, -127, 127);
  EXPECT_DOUBLE_EQ(tilt_degrees(t, -60), -60);
  EXPECT_DOUBLE_EQ(tilt_degrees(t, 120), 90);
  // Degrees unit with a physical range: linear map (logical -64..63 = physical -640..630 e-1).
  PenField deg = field(0, 8, -64, 63);
  deg.physical_min = -640;
  deg.physical_max = 630;
  deg.unit = HidUnit{0x14, -1};
  EXPECT_NEAR(tilt_degrees(deg, -64), -64, 1e-9);
  EXPECT_NEAR(tilt_degrees(deg, 10), 10, 1e-9);
  // Radians, physical -1..1 rad over -100..100.
  PenField rad = field(0, 8, -100, 100);
  rad.physical_min = -1;
  rad.physical_max = 1;
  rad.unit = HidUnit{0x12, 0};
  EXPECT_NEAR(tilt_degrees(rad, 50), 28.64788975654116, 1e-9);
  // An inherited non-angle unit (Huion's inch^3 placeholder) is ignored.
  PenField huion = field(0, 8, -127, 127);
  huion.physical_max = 2048;
  huion.unit = HidUnit{0x33, -3};
  EXPECT_DOUBLE_EQ(tilt_degrees(huion, 45), 45);
  EXPECT_EQ(raw_from_degrees(deg, 10), 10);
  EXPECT_EQ(raw_from_degrees(rad, 28.64788975654116), 50);
  EXPECT_EQ(raw_from_degrees(t, 200), 127);
}

TEST(Decode, HostileReports) {
  const ReportDecoder dec(pen_map(load("huion_hs610_256c_006d.hid")));
  const std::vector<std::uint8_t> good = hex_bytes("0a c0 6b 38 bd 18 00 00 3c e7");
  const auto r = dec.decode(good, 1.5);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->raw.x, 0x386b);
  EXPECT_EQ(r->raw.y, 0x18bd);
  EXPECT_EQ(r->raw.tilt_x, 0x3c);
  EXPECT_EQ(r->raw.tilt_y, -25);
  EXPECT_TRUE(r->in_range);
  EXPECT_FALSE(r->tip);
  EXPECT_DOUBLE_EQ(r->time, 1.5);
  auto message = [&](const std::vector<std::uint8_t>& bytes) -> std::string {
    try {
      dec.decode(bytes, 0);
    } catch (const HidReportError& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_EQ(message({}), "empty input report");
  EXPECT_EQ(message(hex_bytes("0a c0 6b 38 bd")),
            "input report ID 10 is 5 bytes, the descriptor declares 10");
  EXPECT_EQ(message(hex_bytes("0a")), "input report ID 10 is 1 bytes, the descriptor declares 10");
  EXPECT_EQ(message(hex_bytes("0b c0 6b 38 bd 18 00 00 3c e7")),
            "input report ID 11 is not declared by the report descriptor");
  // Longer than declared is accepted (some firmwares pad); the extra bytes are ignored.
  std::vector<std::uint8_t> longer = good;
  longer.resize(64, 0xEE);
  EXPECT_EQ(dec.decode(longer, 0)->raw, r->raw);
}

TEST(Decode, DeclaredNonPenReportsAreSkipped) {
  const ReportDecoder dec(pen_map(load("ugee_m708_v2_28bd_0907.hid")));
  std::vector<std::uint8_t> vendor(64, 0);
  vendor[0] = 11;
  EXPECT_FALSE(dec.decode(vendor, 0));
  vendor.resize(10);
  EXPECT_THROW(dec.decode(vendor, 0), HidReportError);  // declared as 64 bytes
}

TEST(Decode, TouchWithoutInRangeUsesTheTip) {
  const PenFieldMap map = pen_map(load("huion_kamvas_pro_19_256c_006b.hid"));
  const PenReportLayout& touch = *map.find(4);
  TabletReport s;
  s.tip = true;
  s.u = 0.25;
  s.v = 0.75;
  s.pressure = 0.5;
  s.raw = quantise(touch, s);
  const auto r = ReportDecoder(map).decode(encode_report(map, touch, s), 0);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->kind, DigitizerKind::touch);
  EXPECT_TRUE(r->in_range);
  EXPECT_TRUE(r->tip);
  EXPECT_NEAR(r->u, 0.25, 0.5 / 32767);
  EXPECT_NEAR(r->pressure, 0.5, 0.5 / 8191);
  s.tip = false;
  EXPECT_FALSE(ReportDecoder(map).decode(encode_report(map, touch, s), 0)->in_range);
}

TEST(Encode, ValuesThatDoNotFitAreErrors) {
  const PenFieldMap map = pen_map(load("huion_hs610_256c_006d.hid"));
  TabletReport s;
  s.raw.tilt_x = 128;  // 8-bit signed
  EXPECT_THROW(encode_report(map, map.reports[0], s), HidReportError);
  s.raw.tilt_x = -128;
  EXPECT_NO_THROW(encode_report(map, map.reports[0], s));
  s.raw.x = 65536;
  EXPECT_THROW(encode_report(map, map.reports[0], s), HidReportError);
  s.raw.x = -1;
  EXPECT_THROW(encode_report(map, map.reports[0], s), HidReportError);
}

/// What decoding an encoded state must give: absent switches read false, a missing In Range
/// follows the tip, and the normalised values are those of the quantised raw values.
void expect_decoded(const PenReportLayout& l, const TabletReport& want, const TabletReport& got) {
  EXPECT_EQ(got.report_id, l.report_id);
  EXPECT_EQ(got.raw, want.raw);
  EXPECT_EQ(got.tip, l.tip.present() && want.tip);
  EXPECT_EQ(got.in_range, l.in_range.present() ? want.in_range : l.tip.present() && want.tip);
  EXPECT_EQ(got.barrel, l.barrel.present() && want.barrel);
  EXPECT_EQ(got.eraser, l.eraser.present() && want.eraser);
  EXPECT_EQ(got.invert, l.invert.present() && want.invert);
  EXPECT_DOUBLE_EQ(got.time, want.time);
  // Quantisation error of at most half a step of each field.
  EXPECT_NEAR(got.u, want.u, 0.5 / double(l.x.logical_max - l.x.logical_min) + 1e-12);
  EXPECT_NEAR(got.v, want.v, 0.5 / double(l.y.logical_max - l.y.logical_min) + 1e-12);
  if (l.pressure.present())
    EXPECT_NEAR(got.pressure, want.pressure,
                0.5 / double(l.pressure.logical_max - l.pressure.logical_min) + 1e-12);
  if (l.tilt_x.present()) EXPECT_NEAR(got.tilt_x, want.tilt_x, 0.5 + 1e-9);
  if (l.tilt_y.present()) EXPECT_NEAR(got.tilt_y, want.tilt_y, 0.5 + 1e-9);
}

class SyntheticRecording : public ::testing::TestWithParam<std::string> {};

TEST_P(SyntheticRecording, CheckedInFileIsTheHandPackedPathAndTheEncoderAgrees) {
  const HidRecording source = load(GetParam());
  const HidRecording made = synthetic_recording(source, GetParam());  // packed by hand
  const std::string path = hid_data(synthetic_name(GetParam()));
  if (std::getenv("SKETCH_WRITE_SYNTHETIC_HID")) {
    std::ofstream out(path);
    write_hid_recording(out, made);
    GTEST_SKIP() << "wrote " << path << "; nothing compared";
  }
  // The checked-in file: the source's descriptor and ids, and the hand-packed reports.
  const HidRecording file = load(synthetic_name(GetParam()));
  EXPECT_EQ(file.descriptor, source.descriptor);
  EXPECT_EQ(file.vendor_id, source.vendor_id);
  EXPECT_EQ(file.product_id, source.product_id);
  EXPECT_EQ(file.name, source.name);
  ASSERT_EQ(file.events.size(), made.events.size());
  // libsketch's encoder, through the layout its parser finds, gives the same bytes.
  const PenFieldMap map = pen_map(source);
  const PenReportLayout* layout = map.find(hand_layout(GetParam()).report_id);
  ASSERT_TRUE(layout);
  const std::vector<TabletReport> states = synthetic_path(*layout, 400);
  ASSERT_EQ(states.size(), file.events.size());
  for (std::size_t i = 0; i < file.events.size(); ++i) {
    SCOPED_TRACE("report " + std::to_string(i));
    EXPECT_EQ(file.events[i].time_us, made.events[i].time_us);
    ASSERT_EQ(file.events[i].data, made.events[i].data) << path << " differs from the hand packing";
    ASSERT_EQ(encode_report(map, *layout, states[i]), made.events[i].data)
        << "the encoder differs from the hand packing";
  }
}

// Real tablets' own reports: decoding each one and encoding the result gives back the bytes the
// tablet sent, in every field the descriptor declares (padding and the repeated usages hold
// whatever the firmware put there, so they are masked out; the encoder writes 0 there).
TEST(RealRecordings, ReencodingEveryReportGivesTheTabletsBytes) {
  for (const std::string name : {"huion_hs610_256c_006d.hid", "xppen_artist_16_pro_28bd_900a.hid",
                                 "ugee_m708_v2_28bd_0907.hid"}) {
    SCOPED_TRACE(name);
    const HidRecording rec = load(name);
    const PenFieldMap map = pen_map(rec);
    const ReportDecoder decoder(map);
    const HandLayout& hand = hand_layout(name);
    const std::vector<std::uint8_t> mask = hand_mask(hand);
    std::size_t compared = 0;
    for (std::size_t i = 0; i < rec.events.size(); ++i) {
      const std::vector<std::uint8_t>& real = rec.events[i].data;
      if (real.empty() || real[0] != hand.report_id) continue;
      const auto decoded = decoder.decode(real, 0);
      ASSERT_TRUE(decoded) << "event " << i;
      const std::vector<std::uint8_t> again =
          encode_report(map, *map.find(hand.report_id), *decoded);
      ASSERT_EQ(again.size(), real.size()) << "event " << i;
      for (std::size_t b = 0; b < real.size(); ++b) {
        ASSERT_EQ(again[b] & mask[b], real[b] & mask[b]) << "event " << i << " byte " << b;
        ASSERT_EQ(again[b] & ~mask[b], 0) << "event " << i << " byte " << b;
      }
      ++compared;
    }
    EXPECT_GT(compared, 5000u);
  }
}

TEST_P(SyntheticRecording, DecodesBackToThePath) {
  const HidRecording rec = load(synthetic_name(GetParam()));
  const PenFieldMap map = pen_map(rec);
  const PenReportLayout* layout = nullptr;
  for (const PenReportLayout& l : map.reports)
    if (l.kind == DigitizerKind::pen && !layout) layout = &l;
  ASSERT_TRUE(layout);
  const std::vector<TabletReport> path = synthetic_path(*layout, 400);
  const std::vector<TabletReport> got = decode_all(rec);
  ASSERT_EQ(got.size(), path.size());
  std::size_t tips = 0, hovering = 0, erasers = 0;
  for (std::size_t i = 0; i < path.size(); ++i) {
    SCOPED_TRACE("report " + std::to_string(i));
    expect_decoded(*layout, path[i], got[i]);
    tips += got[i].tip;
    hovering += got[i].in_range && !got[i].tip;
    erasers += got[i].eraser;
    // Re-encoding the decoded state gives the same bytes: the codec is exact.
    ASSERT_EQ(encode_report(map, *layout, got[i]), rec.events[i].data);
  }
  EXPECT_EQ(tips, 360u);
  EXPECT_EQ(hovering, 30u);
  if (layout->eraser.present()) {
    EXPECT_GT(erasers, 0u);
  } else {
    EXPECT_EQ(erasers, 0u);
  }
}

INSTANTIATE_TEST_SUITE_P(Tablets, SyntheticRecording, ::testing::ValuesIn(synthetic_sources()),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           std::string n = info.param.substr(0, info.param.size() - 4);
                           for (char& c : n)
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return n;
                         });

}  // namespace
}  // namespace sketch::tablet::test
