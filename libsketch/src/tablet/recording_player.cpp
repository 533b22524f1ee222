// SPDX-License-Identifier: BSD-3-Clause
#include "sketch/tablet/recording_player.h"

#include "sketch/tablet/hid_descriptor.h"

namespace sketch::tablet {

RecordingPlayer::RecordingPlayer(HidRecording recording, BadReports bad)
    : recording_(std::move(recording)),
      decoder_(build_pen_field_map(parse_report_descriptor(recording_.descriptor))),
      bad_policy_(bad) {}

std::int64_t RecordingPlayer::next_due_us() const {
  return recording_.events[next_].time_us - recording_.events.front().time_us;
}

std::optional<TabletReport> RecordingPlayer::play_next() {
  const std::int64_t due = next_due_us();
  const HidEvent& e = recording_.events[next_++];
  std::optional<TabletReport> r;
  try {
    r = decoder_.decode(e.data, double(due) * 1e-6);
  } catch (const HidReportError&) {
    if (bad_policy_ == BadReports::fail) throw;
    ++bad_;
    return std::nullopt;
  }
  if (!r) ++other_;
  return r;
}

void RecordingPlayer::rewind() {
  next_ = 0;
  other_ = 0;
  bad_ = 0;
}

}  // namespace sketch::tablet
