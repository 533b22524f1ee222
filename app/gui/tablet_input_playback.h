// SPDX-License-Identifier: GPL-3.0-or-later
// Playing a .hid recording into the view as if drawn: a QTimer on the UI thread paces libsketch's
// RecordingPlayer, delivering each decoded report when its recorded timestamp comes (real
// time), or as fast as possible (in time slices, so the window stays responsive) for tests and
// quick demos.
#pragma once

#include <QElapsedTimer>
#include <QObject>
#include <QTimer>

#include <cstdint>
#include <functional>
#include <optional>

#include "sketch/tablet/recording_player.h"

namespace sketch::gui {

enum class PlaybackSpeed { realtime, fast };

class HidPlayback : public QObject {
  Q_OBJECT
 public:
  /// Parses the descriptor: throws TabletError (HidDescriptorError, NoPenCollectionError).
  HidPlayback(tablet::HidRecording recording, PlaybackSpeed speed, QObject* parent = nullptr);

  /// Each pen/touch report, in file order, with `time` = seconds since the first event.
  std::function<void(const tablet::TabletReport&)> on_report;

  void start();
  void stop();  ///< no more reports; does not emit finished()
  bool running() const { return running_; }

  const tablet::PenFieldMap& map() const { return player_.map(); }
  const tablet::HidRecording& recording() const { return player_.recording(); }
  std::size_t delivered() const { return player_.played(); }  ///< events played so far

 signals:
  /// Every event was played.
  void finished();

 private:
  void tick();

  tablet::RecordingPlayer player_;
  PlaybackSpeed speed_;
  QTimer timer_;
  QElapsedTimer clock_;
  bool running_ = false;
  std::int64_t last_tick_end_ns_ = -1;  ///< on clock_, when the last fast turn ended
};

}  // namespace sketch::gui
