// SPDX-License-Identifier: BSD-3-Clause
// The hid-recorder text format: reading the real captures, writing, and bad files.
#include "sketch/tablet/hid_recording.h"

#include <gtest/gtest.h>

#include <sstream>

#include "tablet_test_support.h"

namespace sketch::tablet::test {
namespace {

HidRecording parse(const std::string& text) {
  std::istringstream in(text);
  return read_hid_recording(in, "t.hid");
}

std::string error_of(const std::string& text) {
  try {
    parse(text);
  } catch (const HidRecordingError& e) {
    return e.what();
  }
  return "";
}

const char* kHeader = "R: 3 05 0d 09\nN: Test\nI: 3 256c 006d\n";

TEST(HidRecording, ReadsAllLineTypes) {
  const HidRecording r = parse(
      "# first comment\n"
      "D: 0\n"
      "R: 4 05 0D 09 02\r\n"
      "N: HUION Huion Tablet  \n"
      "P: usb-0000:00:14.0-1/input1\n"
      "I: 3 256c 6d\n"
      "\n"
      "E: 000000.000000 3 0a c0 6b\n"
      "E: 12.5 2 01 ff\n");
  EXPECT_EQ(r.comments, std::vector<std::string>{" first comment"});
  EXPECT_EQ(r.descriptor, (std::vector<std::uint8_t>{0x05, 0x0d, 0x09, 0x02}));
  EXPECT_EQ(r.descriptor_line, 3u);
  EXPECT_EQ(r.name, "HUION Huion Tablet");
  EXPECT_EQ(r.phys, "usb-0000:00:14.0-1/input1");
  EXPECT_EQ(r.bus, 3u);
  EXPECT_EQ(r.vendor_id, 0x256c);
  EXPECT_EQ(r.product_id, 0x006d);
  ASSERT_EQ(r.events.size(), 2u);
  EXPECT_EQ(r.events[0].time_us, 0);
  EXPECT_EQ(r.events[0].line, 8u);
  EXPECT_EQ(r.events[1].time_us, 12'500'000);
  EXPECT_EQ(r.events[1].data, (std::vector<std::uint8_t>{0x01, 0xff}));
  EXPECT_DOUBLE_EQ(r.events[1].seconds(), 12.5);
}

TEST(HidRecording, WritesHidRecorderLayoutAndReadsItBack) {
  HidRecording r;
  r.name = "XP-Pen Artist16 Pro";
  r.bus = 3;
  r.vendor_id = 0x28bd;
  r.product_id = 0x900a;
  r.descriptor = {0x05, 0x0d, 0xa1, 0x01, 0xc0};
  r.comments = {" made by a test"};
  r.events.push_back({1'234'567, {0x07, 0xa0, 0x00}, 0});
  r.events.push_back({62'000'001, {0x07}, 0});
  std::ostringstream out;
  write_hid_recording(out, r);
  EXPECT_EQ(out.str(),
            "# made by a test\n"
            "N: XP-Pen Artist16 Pro\n"
            "R: 5 05 0d a1 01 c0\n"
            "I: 3 28bd 900a\n"
            "E: 000001.234567 3 07 a0 00\n"
            "E: 000062.000001 1 07\n");
  const HidRecording back = parse(out.str());
  EXPECT_EQ(back.name, r.name);
  EXPECT_EQ(back.descriptor, r.descriptor);
  EXPECT_EQ(back.comments, r.comments);
  ASSERT_EQ(back.events.size(), 2u);
  EXPECT_EQ(back.events[0].time_us, 1'234'567);
  EXPECT_EQ(back.events[1].data, r.events[1].data);
}

TEST(HidRecording, RealCapturesRoundTrip) {
  for (const char* name : {"huion_hs610_256c_006d.hid", "xppen_artist_16_pro_28bd_900a.hid",
                           "ugee_m708_v2_28bd_0907.hid", "wacom_intuos_s_ctl4100_056a_0374.hid"}) {
    SCOPED_TRACE(name);
    const HidRecording a = load(name);
    std::ostringstream out;
    write_hid_recording(out, a);
    const HidRecording b = parse(out.str());
    EXPECT_EQ(b.name, a.name);
    EXPECT_EQ(b.vendor_id, a.vendor_id);
    EXPECT_EQ(b.product_id, a.product_id);
    EXPECT_EQ(b.descriptor, a.descriptor);
    EXPECT_EQ(b.comments, a.comments);
    ASSERT_EQ(b.events.size(), a.events.size());
    for (std::size_t i = 0; i < a.events.size(); ++i) {
      ASSERT_EQ(b.events[i].time_us, a.events[i].time_us);
      ASSERT_EQ(b.events[i].data, a.events[i].data);
    }
  }
  // The E: lines we write are the very lines hid-recorder wrote.
  const HidRecording h = load("huion_hs610_256c_006d.hid");
  std::ostringstream e;
  write_hid_event(e, h.events[2]);
  EXPECT_EQ(e.str(), "E: 000000.009973 10 0a c0 6b 38 bd 18 00 00 1d e8\n");
}

TEST(HidRecordingBad, MessagesNameFileLineAndProblem) {
  EXPECT_EQ(error_of("R: 3 05 0d\n"),
            "t.hid:1: report descriptor length says 3 bytes but 2 follow");
  EXPECT_EQ(error_of("R: 1 05 0d\n"),
            "t.hid:1: report descriptor has more than the 1 bytes its length says");
  EXPECT_EQ(error_of("R: 2 05 zz\n"), "t.hid:1: report descriptor byte 'zz' is not a hex byte");
  EXPECT_EQ(error_of("R: 2 05 123\n"), "t.hid:1: report descriptor byte '123' is not a hex byte");
  EXPECT_EQ(error_of("R: x 05\n"), "t.hid:1: report descriptor length 'x' is not a number");
  EXPECT_EQ(error_of("R: 99999999999 05\n"),
            "t.hid:1: report descriptor length 99999999999 is more than 65536");
  EXPECT_EQ(error_of("R: 0\n"), "t.hid:1: empty report descriptor");
  EXPECT_EQ(error_of("E: 0.000000 1 01\nR: 1 05\n"),
            "t.hid:1: E: line before the R: report descriptor line");
  EXPECT_EQ(error_of(std::string(kHeader) + "R: 1 05\n"),
            "t.hid:4: second R: line (one report descriptor per recording)");
  EXPECT_EQ(error_of(std::string(kHeader) + "E: 1.5x 1 01\n"),
            "t.hid:4: timestamp '1.5x' is not <seconds>.<microseconds>");
  EXPECT_EQ(error_of(std::string(kHeader) + "E: 1 1 01\n"),
            "t.hid:4: timestamp '1' is not <seconds>.<microseconds>");
  EXPECT_EQ(error_of(std::string(kHeader) + "E: 1.1234567 1 01\n"),
            "t.hid:4: timestamp '1.1234567' is not <seconds>.<microseconds>");
  EXPECT_EQ(error_of(std::string(kHeader) + "E: 0.000001 3 01 02\n"),
            "t.hid:4: event length says 3 bytes but 2 follow");
  EXPECT_EQ(error_of(std::string(kHeader) + "E: 0.000001 0\n"), "t.hid:4: empty event");
  EXPECT_EQ(error_of(std::string(kHeader) + "E: 0.000001 20000\n"),
            "t.hid:4: event length 20000 is more than 16384");
  EXPECT_EQ(error_of(std::string(kHeader) + "E: 0.000001\n"), "t.hid:4: missing event length");
  EXPECT_EQ(error_of("I: 3 256c\nR: 1 05\n"), "t.hid:1: missing product ID");
  EXPECT_EQ(error_of("I: 3 256c 6d 7\nR: 1 05\n"),
            "t.hid:1: unexpected text at the end of the line");
  EXPECT_EQ(error_of("I: 3 1256c 6d\n"), "t.hid:1: vendor ID 1256c is more than 65535");
  EXPECT_EQ(error_of("D: 1\n"),
            "t.hid:1: recordings of more than one device are not supported (only D: 0)");
  EXPECT_EQ(error_of("X: what\n"), "t.hid:1: unknown line type 'X:'");
  EXPECT_EQ(error_of("hello\n"), "t.hid:1: not a hid-recorder line (expected 'X: ...')");
  EXPECT_EQ(error_of("# only a comment\n"),
            "t.hid:1: no R: line (the report descriptor) in the file");
  EXPECT_EQ(error_of(""), "t.hid:0: no R: line (the report descriptor) in the file");
}

TEST(HidRecordingBad, MissingFile) {
  try {
    read_hid_recording_file("/nonexistent/x.hid");
    FAIL();
  } catch (const HidRecordingError& e) {
    EXPECT_STREQ(e.what(), "/nonexistent/x.hid:0: cannot open file");
  }
}

TEST(HidRecordingBad, LimitsAreEnforced) {
  RecordingLimits l;
  l.max_events = 2;
  std::istringstream in(std::string(kHeader) + "E: 0.0 1 01\nE: 0.0 1 01\nE: 0.0 1 01\n");
  EXPECT_THROW(read_hid_recording(in, "t.hid", l), HidRecordingError);
  l = {};
  l.max_line_bytes = 10;
  std::istringstream in2("# a comment that is too long\n");
  EXPECT_THROW(read_hid_recording(in2, "t.hid", l), HidRecordingError);
}

}  // namespace
}  // namespace sketch::tablet::test
