// SPDX-License-Identifier: BSD-3-Clause
// Playing a .hid recording as pen reports: the one replay path of the app (paced by a timer on
// the UI thread) and of `sketch3d-cli hid replay` (all at once). It decodes each event with the
// recording's own descriptor and times it from the recording's first event.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>

#include "sketch/tablet/hid_recording.h"
#include "sketch/tablet/report_decoder.h"

namespace sketch::tablet {

class RecordingPlayer {
 public:
  /// What to do with an event the descriptor cannot decode (an undeclared report ID, a short
  /// report): skip it and count it, as a live session does, or throw its HidReportError.
  enum class BadReports { skip, fail };

  /// Parses the recording's descriptor: throws TabletError (HidDescriptorError,
  /// NoPenCollectionError) when it has no pen or touch collection to play.
  explicit RecordingPlayer(HidRecording recording, BadReports bad = BadReports::skip);

  const HidRecording& recording() const { return recording_; }
  const PenFieldMap& map() const { return decoder_.map(); }

  /// Every event was played.
  bool done() const { return next_ >= recording_.events.size(); }
  /// Events played so far (decoded, not pen reports, or skipped).
  std::size_t played() const { return next_; }
  /// Events that decoded to a report that is not a pen/touch report.
  std::size_t other_reports() const { return other_; }
  /// Events skipped because they could not be decoded (BadReports::skip).
  std::size_t bad_reports() const { return bad_; }

  /// When the next event is due, in microseconds after the first event. Only when !done().
  std::int64_t next_due_us() const;

  /// Plays the next event (only when !done()): its pen/touch report, with `time` in seconds
  /// after the first event, or nothing for an event that is not one (or was skipped).
  std::optional<TabletReport> play_next();

  /// Back to the first event; the counts start again.
  void rewind();

 private:
  HidRecording recording_;
  ReportDecoder decoder_;
  BadReports bad_policy_;
  std::size_t next_ = 0;
  std::size_t other_ = 0;
  std::size_t bad_ = 0;
};

}  // namespace sketch::tablet
