// SPDX-License-Identifier: GPL-3.0-or-later
#include "recording_device.h"

#include <algorithm>
#include <chrono>
#include <cstring>
#include <thread>

namespace sketch::test {

using namespace sketch::tablet;

RecordingDevice::RecordingDevice(HidRecording recording, AtEnd at_end, bool realtime)
    : recording_(std::move(recording)), at_end_(at_end), realtime_(realtime) {}

TabletDeviceInfo RecordingDevice::info() const {
  TabletDeviceInfo i;
  i.path = "recording:" + recording_.name;
  i.bus = recording_.bus;
  i.vendor_id = recording_.vendor_id;
  i.product_id = recording_.product_id;
  i.product = recording_.name;
  return i;
}

namespace {

std::int64_t now_us() {
  return std::chrono::duration_cast<std::chrono::microseconds>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

}  // namespace

std::size_t RecordingDevice::read_report(std::span<std::uint8_t> buffer, int timeout_ms) {
  const std::size_t i = next_.load();
  if (i >= recording_.events.size()) {
    if (at_end_ == AtEnd::unplug) throw TabletDeviceError("device disconnected (end of recording)");
    std::this_thread::sleep_for(std::chrono::milliseconds(std::max(timeout_ms, 0)));
    return 0;
  }
  const HidEvent& e = recording_.events[i];
  if (realtime_) {
    if (start_us_ < 0) start_us_ = now_us() - recording_.events.front().time_us;
    const std::int64_t wait = start_us_ + e.time_us - now_us();
    if (wait > std::int64_t(timeout_ms) * 1000) {
      std::this_thread::sleep_for(std::chrono::milliseconds(std::max(timeout_ms, 0)));
      return 0;
    }
    if (wait > 0) std::this_thread::sleep_for(std::chrono::microseconds(wait));
  }
  const std::size_t n = std::min(buffer.size(), e.data.size());  // hid_read truncates likewise
  std::memcpy(buffer.data(), e.data.data(), n);
  next_.store(i + 1);
  return n;
}

}  // namespace sketch::test
