#include "tablet_input_playback.h"

#include <algorithm>

#include "sketch/tablet/hid_descriptor.h"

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
      recording_(std::move(recording)),
      decoder_(build_pen_field_map(parse_report_descriptor(recording_.descriptor))),
      speed_(speed) {
  timer_.setSingleShot(true);
  timer_.setTimerType(Qt::PreciseTimer);
  connect(&timer_, &QTimer::timeout, this, &HidPlayback::tick);
}

void HidPlayback::start() {
  next_ = 0;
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
  const auto& events = recording_.events;
  const std::int64_t t0 = events.empty() ? 0 : events.front().time_us;
  const std::int64_t start_ns = clock_.nsecsElapsed(), now_us = start_ns / 1000;
  const std::int64_t slice_ns =
      std::max(fast_slice_ns, last_tick_end_ns_ < 0 ? 0 : start_ns - last_tick_end_ns_);
  std::size_t batch = 0;
  while (running_ && next_ < events.size()) {
    const HidEvent& e = events[next_];
    const std::int64_t due = e.time_us - t0;
    if (speed_ == PlaybackSpeed::realtime
            ? due > now_us
            : batch > 0 && clock_.nsecsElapsed() - start_ns >= slice_ns)
      break;
    ++next_;
    ++batch;
    std::optional<TabletReport> r;
    try {
      r = decoder_.decode(e.data, double(due) * 1e-6);
    } catch (const HidReportError&) {
      continue;  // skipped, like a live session does
    }
    if (r && on_report) on_report(*r);  // may stop() us
  }
  if (!running_) return;
  if (next_ >= events.size()) {
    running_ = false;
    emit finished();
    return;
  }
  if (speed_ == PlaybackSpeed::fast) {
    last_tick_end_ns_ = clock_.nsecsElapsed();
    timer_.start(0);
  } else {
    const std::int64_t wait_us = events[next_].time_us - t0 - clock_.nsecsElapsed() / 1000;
    timer_.start(int(std::clamp<std::int64_t>(wait_us / 1000, 0, 1000)));
  }
}

}  // namespace sketch::gui
