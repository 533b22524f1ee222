// SPDX-License-Identifier: GPL-3.0-or-later
// "Record input": every report read from a raw device is captured, in hid-recorder format
// (docs/tablet.md), with the device's descriptor and name. The reports stream into a temporary
// file next to the target while recording (from the session's reader thread); stop() renames it
// into place, so the target is either absent/old or a complete recording, never half written.
#pragma once

#include <chrono>
#include <cstdint>
#include <fstream>
#include <memory>
#include <mutex>
#include <optional>
#include <span>
#include <string>

#include "sketch/tablet/hid_recording.h"
#include "sketch/tablet/tablet_device.h"

namespace sketch::gui {

class HidRecorder {
 public:
  /// Opens `<path>.partial-<pid>` and writes the header. Throws std::runtime_error when the
  /// file cannot be written.
  HidRecorder(const std::string& path, const tablet::HidRecording& header);
  ~HidRecorder();  ///< without stop(): removes the temporary file
  HidRecorder(const HidRecorder&) = delete;
  HidRecorder& operator=(const HidRecorder&) = delete;

  /// One report as read (any thread). Timestamps start at the first report.
  void add(std::span<const std::uint8_t> report);
  /// Flushes, closes and renames the temporary file to the target. Throws std::runtime_error
  /// (the temporary file is then kept, and named in the message).
  void stop();

  const std::string& path() const { return path_; }
  std::size_t reports() const;

 private:
  std::string path_, temp_;
  mutable std::mutex mutex_;
  std::ofstream out_;
  std::optional<std::chrono::steady_clock::time_point> first_;
  std::size_t reports_ = 0;
  bool stopped_ = false;
};

/// A device that hands every report it reads to the recorder set on it, if any. The session
/// owns it; the UI thread sets and clears the recorder.
class RecordingTap : public tablet::TabletDevice {
 public:
  explicit RecordingTap(std::unique_ptr<tablet::TabletDevice> device)
      : device_(std::move(device)) {}

  tablet::TabletDeviceInfo info() const override { return device_->info(); }
  std::vector<std::uint8_t> report_descriptor() override { return device_->report_descriptor(); }
  std::size_t read_report(std::span<std::uint8_t> buffer, int timeout_ms) override;

  /// Set (or clear, with nullptr) where reports go from the next read on.
  void set_recorder(std::shared_ptr<HidRecorder> recorder);

 private:
  std::unique_ptr<tablet::TabletDevice> device_;
  std::mutex mutex_;
  std::shared_ptr<HidRecorder> recorder_;
};

}  // namespace sketch::gui
