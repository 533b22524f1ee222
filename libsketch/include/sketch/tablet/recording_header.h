// SPDX-License-Identifier: BSD-3-Clause
// The header of a new .hid recording of a device: its descriptor, name and ids, and a summary
// of the pen fields as comments (what hid-recorder users expect to find at the top).
#pragma once

#include <string>

#include "sketch/tablet/hid_recording.h"
#include "sketch/tablet/tablet_device.h"

namespace sketch::tablet {

/// `origin` says who recorded and from where (a comment line). When the descriptor describes
/// no pen, the recording still gets made; the reason goes into the comments and `*warning`.
HidRecording recording_header(TabletDevice& device, const std::string& origin,
                              std::string* warning = nullptr);

}  // namespace sketch::tablet
