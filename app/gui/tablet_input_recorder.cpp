// SPDX-License-Identifier: GPL-3.0-or-later
#include "tablet_input_recorder.h"

#include <unistd.h>

#include <filesystem>
#include <stdexcept>

namespace sketch::gui {

using namespace sketch::tablet;

HidRecorder::HidRecorder(const std::string& path, const HidRecording& header)
    : path_(path), temp_(path + ".partial-" + std::to_string(::getpid())) {
  out_.open(temp_, std::ios::binary | std::ios::trunc);
  if (!out_) throw std::runtime_error(temp_ + ": cannot write file");
  write_hid_header(out_, header);
  out_.flush();
  if (!out_) throw std::runtime_error(temp_ + ": writing failed");
}

HidRecorder::~HidRecorder() {
  std::lock_guard lock(mutex_);
  if (stopped_) return;
  out_.close();
  std::error_code ignored;
  std::filesystem::remove(temp_, ignored);
}

void HidRecorder::add(std::span<const std::uint8_t> report) {
  const auto now = std::chrono::steady_clock::now();
  std::lock_guard lock(mutex_);
  if (stopped_) return;
  if (!first_) first_ = now;
  HidEvent e;
  e.time_us = std::chrono::duration_cast<std::chrono::microseconds>(now - *first_).count();
  e.data.assign(report.begin(), report.end());
  write_hid_event(out_, e);
  ++reports_;
}

void HidRecorder::stop() {
  std::lock_guard lock(mutex_);
  if (stopped_) return;
  stopped_ = true;
  out_.flush();
  const bool ok = bool(out_);
  out_.close();
  if (!ok || out_.fail())
    throw std::runtime_error("writing " + temp_ + " failed; what was recorded is kept there");
  std::error_code ec;
  std::filesystem::rename(temp_, path_, ec);
  if (ec)
    throw std::runtime_error("cannot rename " + temp_ + " to " + path_ + ": " + ec.message() +
                             "; the recording is kept in " + temp_);
}

std::size_t HidRecorder::reports() const {
  std::lock_guard lock(mutex_);
  return reports_;
}

std::size_t RecordingTap::read_report(std::span<std::uint8_t> buffer, int timeout_ms) {
  const std::size_t n = device_->read_report(buffer, timeout_ms);
  if (n == 0) return 0;
  std::shared_ptr<HidRecorder> recorder;
  {
    std::lock_guard lock(mutex_);
    recorder = recorder_;
  }
  if (recorder) recorder->add(buffer.first(n));
  return n;
}

void RecordingTap::set_recorder(std::shared_ptr<HidRecorder> recorder) {
  std::lock_guard lock(mutex_);
  recorder_ = std::move(recorder);
}

}  // namespace sketch::gui
