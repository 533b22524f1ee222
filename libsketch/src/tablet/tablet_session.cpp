// SPDX-License-Identifier: BSD-3-Clause
#include "sketch/tablet/tablet_session.h"

#include <chrono>
#include <vector>

#include "sketch/tablet/hid_descriptor.h"

namespace sketch::tablet {

void StrokeTracker::feed(const TabletReport& r) {
  if (r.kind == DigitizerKind::touch && !strokes_from_touch_) return;
  const bool down = r.tip && r.in_range;
  if (!in_stroke_ && down) {
    in_stroke_ = true;
    if (callbacks_.on_stroke_begin) callbacks_.on_stroke_begin(r);
  }
  if (in_stroke_ && down) {
    if (callbacks_.on_stroke_sample) callbacks_.on_stroke_sample(r);
    return;
  }
  if (in_stroke_ && !down) finish(StrokeEnd::pen_lifted);
}

void StrokeTracker::finish(StrokeEnd reason) {
  if (!in_stroke_) return;
  in_stroke_ = false;
  if (callbacks_.on_stroke_end) callbacks_.on_stroke_end(reason);
}

TabletSession::TabletSession(std::unique_ptr<TabletDevice> device, TabletCallbacks callbacks)
    : device_(std::move(device)), callbacks_(std::move(callbacks)) {}

TabletSession::~TabletSession() {
  stop();
}

void TabletSession::start() {
  if (thread_.joinable() || finished_) throw TabletError("tablet session already started");
  const std::vector<std::uint8_t> descriptor = device_->report_descriptor();
  decoder_.emplace(build_pen_field_map(parse_report_descriptor(descriptor)));
  thread_ = std::thread([this] { run(); });
}

void TabletSession::stop() {
  stop_ = true;
  if (thread_.joinable() && thread_.get_id() != std::this_thread::get_id()) thread_.join();
}

void TabletSession::wait() {
  if (thread_.joinable() && thread_.get_id() != std::this_thread::get_id()) thread_.join();
}

void TabletSession::run() {
  StrokeTracker tracker(callbacks_);
  std::vector<std::uint8_t> buffer(16384);
  const auto start = std::chrono::steady_clock::now();
  SessionEnd end = SessionEnd::stopped;
  std::string message;
  while (!stop_) {
    std::size_t n = 0;
    try {
      n = device_->read_report(buffer, read_timeout_ms);
    } catch (const TabletDeviceError& e) {
      end = SessionEnd::device_lost;
      message = e.what();
      break;
    }
    if (n == 0) continue;
    const double t =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::optional<TabletReport> r;
    try {
      r = decoder_->decode(std::span(buffer.data(), n), t);
    } catch (const HidReportError&) {
      ++bad_reports_;
      continue;
    }
    if (!r) continue;
    ++reports_;
    if (callbacks_.on_report) callbacks_.on_report(*r);
    tracker.feed(*r);
  }
  tracker.finish(StrokeEnd::interrupted);
  finished_ = true;
  if (callbacks_.on_session_end) callbacks_.on_session_end(end, message);
}

}  // namespace sketch::tablet
