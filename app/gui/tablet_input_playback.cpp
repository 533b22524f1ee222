// SPDX-License-Identifier: GPL-3.0-or-later
#include "tablet_input_playback.h"

#include <algorithm>

namespace sketch::gui {

using namespace sketch::tablet;

namespace {
/// Playing fast, each event-loop turn plays reports for at least this long, and at least as long
/// as the rest of the loop took since the last turn (mostly rendering the view): a slow renderer
/// (software GL draws a big scan in hundreds of milliseconds) gets at most about half the time,
/// instead of a frame every few reports.
constexpr std::int64_t fast_slice_ns = 16'000'000;
}  // namespace

HidPlayback::HidPlayback(HidRecording recording, PlaybackSpeed speed, QObject* parent)
    : QObject(parent),
      player_(std::move(recording), RecordingPlayer::BadReports::skip),
      speed_(speed) {
  timer_.setSingleShot(true);
  timer_.setTimerType(Qt::PreciseTimer);
  connect(&timer_, &QTimer::timeout, this, &HidPlayback::tick);
}

void HidPlayback::start() {
  player_.rewind();
  running_ = true;
  last_tick_end_ns_ = -1;
  clock_.start();
  timer_.start(0);
}

void HidPlayback::stop() {
  running_ = false;
  timer_.stop();
}

void HidPlayback::tick() {
  if (!running_) return;
  const std::int64_t start_ns = clock_.nsecsElapsed(), now_us = start_ns / 1000;
  const std::int64_t slice_ns =
      std::max(fast_slice_ns, last_tick_end_ns_ < 0 ? 0 : start_ns - last_tick_end_ns_);
  std::size_t batch = 0;
  while (running_ && !player_.done()) {
    if (speed_ == PlaybackSpeed::realtime
            ? player_.next_due_us() > now_us
            : batch > 0 && clock_.nsecsElapsed() - start_ns >= slice_ns)
      break;
    ++batch;
    const std::optional<TabletReport> r = player_.play_next();
    if (r && on_report) on_report(*r);  // may stop() us
  }
  if (!running_) return;
  if (player_.done()) {
    running_ = false;
    emit finished();
    return;
  }
  if (speed_ == PlaybackSpeed::fast) {
    last_tick_end_ns_ = clock_.nsecsElapsed();
    timer_.start(0);
  } else {
    const std::int64_t wait_us = player_.next_due_us() - clock_.nsecsElapsed() / 1000;
    timer_.start(int(std::clamp<std::int64_t>(wait_us / 1000, 0, 1000)));
  }
}

}  // namespace sketch::gui
