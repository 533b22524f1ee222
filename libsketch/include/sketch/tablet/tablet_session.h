// SPDX-License-Identifier: BSD-3-Clause
// A live tablet: reads reports from a TabletDevice on its own thread, decodes them and turns
// tip-down/tip-up into strokes. When the device goes away (unplugged) the stroke in progress is
// finished and the caller is told; the session then ends cleanly.
#pragma once

#include <atomic>
#include <cstddef>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <thread>

#include "sketch/tablet/report_decoder.h"
#include "sketch/tablet/tablet_device.h"

namespace sketch::tablet {

enum class StrokeEnd {
  pen_lifted,   ///< the tip switch went up (or the pen left the range while down)
  interrupted,  ///< the session ended (device lost or stopped) during the stroke
};

enum class SessionEnd {
  stopped,      ///< stop() was called
  device_lost,  ///< reading failed: unplugged, or another device error
};

/// All callbacks are optional. A session calls them on its reader thread.
struct TabletCallbacks {
  std::function<void(const TabletReport&)> on_report;         ///< every decoded pen/touch report
  std::function<void(const TabletReport&)> on_stroke_begin;   ///< the tip-down report
  std::function<void(const TabletReport&)> on_stroke_sample;  ///< each tip-down report
  std::function<void(StrokeEnd)> on_stroke_end;
  std::function<void(SessionEnd, const std::string& message)> on_session_end;
};

/// Turns a report stream into strokes. Pure and single-threaded; TabletSession drives it.
class StrokeTracker {
 public:
  explicit StrokeTracker(const TabletCallbacks& callbacks, bool strokes_from_touch = false)
      : callbacks_(callbacks), strokes_from_touch_(strokes_from_touch) {}

  void feed(const TabletReport& report);
  /// Ends the stroke in progress, if any, with `reason`.
  void finish(StrokeEnd reason);
  bool in_stroke() const { return in_stroke_; }

 private:
  const TabletCallbacks& callbacks_;
  bool strokes_from_touch_;
  bool in_stroke_ = false;
};

class TabletSession {
 public:
  TabletSession(std::unique_ptr<TabletDevice> device, TabletCallbacks callbacks);
  ~TabletSession();  ///< stops and joins
  TabletSession(const TabletSession&) = delete;
  TabletSession& operator=(const TabletSession&) = delete;

  /// Reads and parses the descriptor (throws TabletDeviceError, HidDescriptorError or
  /// NoPenCollectionError here, before any thread exists), then starts the reader thread.
  void start();
  /// Asks the reader to stop and waits for it; on_session_end(stopped) unless the device was
  /// lost first. Safe to call more than once, and from a callback (then it does not wait).
  void stop();
  /// The reader thread has ended (device lost or stopped).
  bool finished() const { return finished_.load(); }
  /// Blocks until the reader thread has ended by itself (device lost) or stop() was called.
  void wait();

  const ReportDecoder* decoder() const { return decoder_ ? &*decoder_ : nullptr; }
  /// Reports that did not fit the descriptor (skipped; the session goes on).
  std::size_t bad_reports() const { return bad_reports_.load(); }
  std::size_t reports() const { return reports_.load(); }
  int read_timeout_ms = 50;

 private:
  void run();

  std::unique_ptr<TabletDevice> device_;
  TabletCallbacks callbacks_;
  std::optional<ReportDecoder> decoder_;
  std::thread thread_;
  std::atomic<bool> stop_{false};
  std::atomic<bool> finished_{false};
  std::atomic<std::size_t> bad_reports_{0};
  std::atomic<std::size_t> reports_{0};
};

}  // namespace sketch::tablet
