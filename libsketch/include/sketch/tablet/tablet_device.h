// SPDX-License-Identifier: BSD-3-Clause
// The abstract tablet device: what the session needs from hardware. The hidapi implementation
// lives in app/common/hidapi_device.h; tests use RecordingDevice (recording_device.h).
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "sketch/tablet/hid_error.h"

namespace sketch::tablet {

struct TabletDeviceInfo {
  std::string path;       ///< e.g. /dev/hidraw3
  std::uint32_t bus = 3;  ///< Linux bus number: 3 USB, 5 Bluetooth, 0x18 I2C
  std::uint16_t vendor_id = 0;
  std::uint16_t product_id = 0;
  std::string manufacturer;
  std::string product;
  std::string serial;
  std::uint16_t usage_page = 0;  ///< of the top-level collection that was enumerated
  std::uint16_t usage = 0;
  int interface_number = -1;

  /// "manufacturer product", or whichever of them is set.
  std::string name() const;
};

class TabletDevice {
 public:
  virtual ~TabletDevice() = default;

  virtual TabletDeviceInfo info() const = 0;
  /// The raw report descriptor. Throws TabletDeviceError.
  virtual std::vector<std::uint8_t> report_descriptor() = 0;
  /// Waits up to `timeout_ms` for one input report and copies it to `buffer` (report ID first
  /// when the device uses IDs). Returns its length, 0 on timeout. Throws TabletDeviceError when
  /// the device fails or went away (unplugged): the session then ends.
  virtual std::size_t read_report(std::span<std::uint8_t> buffer, int timeout_ms) = 0;
};

}  // namespace sketch::tablet
