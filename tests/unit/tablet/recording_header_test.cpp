#include "sketch/tablet/recording_header.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "sketch/tablet/recording_device.h"
#include "tablet_test_support.h"

namespace sketch::tablet {
namespace {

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
  EXPECT_EQ(h.comments.front(), " recorded by a test");
  EXPECT_GT(h.comments.size(), 2u);  // the pen field summary follows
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
