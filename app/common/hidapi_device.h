// SPDX-License-Identifier: GPL-3.0-or-later
// Pen tablets through hidapi (hidraw backend): enumeration, opening, the report descriptor
// (hidapi 0.13 has no call for it: sysfs, then the HIDIOCGRDESC ioctl) and reading reports.
// The device-independent parts (parsing, decoding, sessions) are in libsketch's sketch/tablet.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "sketch/tablet/tablet_device.h"

namespace sketch::app {

/// HID devices hidapi sees, one entry per top-level collection. With `digitizers_only`, only
/// collections on the digitizer usage page (0x0D). Throws tablet::TabletDeviceError.
std::vector<tablet::TabletDeviceInfo> enumerate_hid_devices(bool digitizers_only);

/// Opens a hidraw device (e.g. /dev/hidraw3). Throws tablet::TabletDeviceError with hidapi's
/// reason (commonly: no permission; see docs/tablet.md for the udev rule).
std::unique_ptr<tablet::TabletDevice> open_hid_device(const std::string& path);

/// The report descriptor of /dev/hidrawN: /sys/class/hidraw/hidrawN/device/report_descriptor,
/// else the HIDIOCGRDESC ioctl on the device node. Throws tablet::TabletDeviceError.
std::vector<std::uint8_t> read_hidraw_descriptor(const std::string& path);

}  // namespace sketch::app
