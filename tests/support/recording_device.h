// SPDX-License-Identifier: GPL-3.0-or-later
// A fake TabletDevice for tests: it hands out a hid-recorder capture's raw reports as a device
// would (optionally at the recorded pace), so the session, link and reconnect paths can be
// tested without hardware. The app's own replay goes through tablet::RecordingPlayer instead.
#pragma once

#include <atomic>
#include <cstddef>

#include "sketch/tablet/hid_recording.h"
#include "sketch/tablet/tablet_device.h"

namespace sketch::test {

class RecordingDevice : public tablet::TabletDevice {
 public:
  enum class AtEnd {
    unplug,  ///< after the last event, reads throw TabletDeviceError (like an unplugged device)
    idle,    ///< after the last event, reads time out
  };

  /// `realtime`: wait between events as the timestamps say (else deliver them at once).
  RecordingDevice(tablet::HidRecording recording, AtEnd at_end, bool realtime = false);

  tablet::TabletDeviceInfo info() const override;
  std::vector<std::uint8_t> report_descriptor() override { return recording_.descriptor; }
  std::size_t read_report(std::span<std::uint8_t> buffer, int timeout_ms) override;

  std::size_t delivered() const { return next_.load(); }

 private:
  tablet::HidRecording recording_;
  AtEnd at_end_;
  bool realtime_;
  std::atomic<std::size_t> next_{0};
  std::int64_t start_us_ = -1;  ///< steady-clock time of the first read (realtime mode)
};

}  // namespace sketch::test
