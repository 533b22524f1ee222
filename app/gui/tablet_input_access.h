// SPDX-License-Identifier: GPL-3.0-or-later
// Whether raw HID tablets can be used here, and what to tell the user when not: no digitizer
// found, or /dev/hidraw* not readable (permissions: a udev rule, or the input/plugdev group).
#pragma once

#include <QString>
#include <QStringList>

#include <vector>

#include "sketch/tablet/tablet_device.h"

namespace sketch::gui {

/// True when the node can be opened for reading and writing (as hidapi does).
bool hidraw_accessible(const QString& path);
/// /dev/hidraw* nodes that exist, and those of them this user cannot open.
QStringList hidraw_nodes(const QString& dev_dir = "/dev");
QStringList inaccessible_hidraw_nodes(const QString& dev_dir = "/dev");

/// How to give this user access (udev rule with uaccess, or a group), for `vendor_id`
/// (0: any vendor).
QString hid_permission_advice(std::uint16_t vendor_id = 0);

/// "" when the list has usable digitizers; otherwise why not and what to do. `enumerate_error`
/// is hidapi's error when enumerating failed.
QString hid_devices_problem(const std::vector<tablet::TabletDeviceInfo>& digitizers,
                            const QString& enumerate_error = {}, const QString& dev_dir = "/dev");

/// One line for the device list: "name — vvvv:pppp — /dev/hidrawN".
QString hid_device_label(const tablet::TabletDeviceInfo& info);

}  // namespace sketch::gui
