// SPDX-License-Identifier: BSD-3-Clause
#include "sketch/tablet/recording_header.h"

#include <sstream>

#include "sketch/tablet/hid_descriptor.h"
#include "sketch/tablet/hid_error.h"
#include "sketch/tablet/pen_fields.h"

namespace sketch::tablet {

HidRecording recording_header(TabletDevice& device, const std::string& origin,
                              std::string* warning) {
  const TabletDeviceInfo info = device.info();
  HidRecording rec;
  rec.descriptor = device.report_descriptor();
  rec.name = info.name();
  rec.bus = info.bus;
  rec.vendor_id = info.vendor_id;
  rec.product_id = info.product_id;
  rec.comments = {" " + origin};
  try {
    std::istringstream lines(
        describe(build_pen_field_map(parse_report_descriptor(rec.descriptor))));
    for (std::string line; std::getline(lines, line);)
      rec.comments.push_back(" " + line);
  } catch (const TabletError& e) {
    rec.comments.push_back(std::string(" ") + e.what());
    if (warning) *warning = e.what();
  }
  return rec;
}

}  // namespace sketch::tablet
