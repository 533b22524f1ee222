// SPDX-License-Identifier: BSD-3-Clause
#include "sketch/tablet/recording_header.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "recording_device.h"
#include "tablet_test_support.h"

namespace sketch::tablet {
namespace {

using sketch::test::RecordingDevice;

bool has_comment(const HidRecording& r, const std::string& text) {
  return std::any_of(r.comments.begin(), r.comments.end(),
                     [&](const std::string& c) { return c.find(text) != std::string::npos; });
}

TEST(RecordingHeader, CarriesTheDeviceAndAPenSummary) {
  RecordingDevice device(test::load("huion_hs610_256c_006d.hid"), RecordingDevice::AtEnd::idle);
  std::string warning;
  const HidRecording h = recording_header(device, "recorded by a test", &warning);
  EXPECT_TRUE(warning.empty()) << warning;
  EXPECT_EQ(h.descriptor, device.report_descriptor());
  EXPECT_EQ(h.vendor_id, device.info().vendor_id);
  EXPECT_EQ(h.product_id, device.info().product_id);
  EXPECT_EQ(h.name, device.info().name());
  // The pen field summary follows, one comment per field, as the HS610's descriptor declares
  // them (tests/data/hid/SOURCES.md, and the hidsummary.py lines at the top of the file): report
  // ID 10 of 10 bytes in the Digitizer/Pen application collection; bits 0-5 Tip, Barrel, Eraser
  // and Invert (repeated), bit 6 In Range, bit 7 padding (bit offsets after the report ID
  // byte); X and Y 16 bits from bit 8 and 24, 0..32767; pressure 16 bits from bit 40, 0..8191;
  // tilts 8 bits from bit 56 and 64, -127..127; physical maximum 2048, unit 0x33 (inch^3),
  // exponent -3, inherited by pressure and tilt.
  const std::vector<std::string> expected = {
      " recorded by a test",
      " report 10 (pen, application 000d:0002, 10 bytes)",
      "   x bit 8 size 16 logical 0..32767 phys 0..2048 unit 0x33 e-3",
      "   y bit 24 size 16 logical 0..32767 phys 0..2048 unit 0x33 e-3",
      "   pressure bit 40 size 16 logical 0..8191 phys 0..2048 unit 0x33 e-3",
      "   tilt_x bit 56 size 8 logical -127..127 phys 0..2048 unit 0x33 e-3",
      "   tilt_y bit 64 size 8 logical -127..127 phys 0..2048 unit 0x33 e-3",
      "   tip bit 0 size 1 logical 0..1",
      "   in_range bit 6 size 1 logical 0..1",
      "   barrel bit 1 size 1 logical 0..1",
      "   eraser bit 2 size 1 logical 0..1",
      "   invert bit 3 size 1 logical 0..1"};
  EXPECT_EQ(h.comments, expected);
  EXPECT_TRUE(h.events.empty());
}

TEST(RecordingHeader, ADescriptorWithoutAPenStillRecordsAndSaysWhy) {
  RecordingDevice device(test::load("wacom_intuos_s_ctl4100_056a_0374.hid"),
                         RecordingDevice::AtEnd::idle);
  std::string warning;
  const HidRecording h = recording_header(device, "origin", &warning);
  EXPECT_NE(warning.find("no pen"), std::string::npos) << warning;
  EXPECT_TRUE(has_comment(h, "no pen"));
  EXPECT_EQ(h.descriptor, device.report_descriptor());
}

}  // namespace
}  // namespace sketch::tablet
