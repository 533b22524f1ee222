// SPDX-License-Identifier: GPL-3.0-or-later
// A live tablet device for the app: a TabletSession reading on its own thread, its reports
// marshalled to the UI thread (queued onto this object, so nothing arrives after it is gone),
// and a RecordingTap in front of the device for "Record input".
#pragma once

#include <QObject>
#include <QString>

#include <functional>
#include <memory>

#include "sketch/tablet/tablet_session.h"
#include "tablet_input_recorder.h"

namespace sketch::gui {

class TabletLink : public QObject {
  Q_OBJECT
 public:
  /// `name` names the device in messages.
  TabletLink(std::unique_ptr<tablet::TabletDevice> device, QString name, QObject* parent = nullptr);
  ~TabletLink() override;  ///< stops the session (no handler is called after that)

  /// Called on the UI thread, in the order the reader saw them.
  std::function<void(const tablet::TabletReport&)> on_report;
  /// The device went away (unplugged) or failed: the message says why. UI thread.
  std::function<void(const QString& message)> on_lost;

  /// Reads the descriptor and starts reading. Throws TabletError (device, descriptor, no pen).
  void start();
  void stop();

  const QString& name() const { return name_; }
  const tablet::PenFieldMap& map() const;
  const tablet::HidRecording& header() const { return header_; }
  RecordingTap& tap() { return *tap_; }

 private:
  QString name_;
  RecordingTap* tap_;  // owned by session_
  tablet::HidRecording header_;
  tablet::TabletSession session_;
};

}  // namespace sketch::gui
