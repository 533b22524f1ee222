// SPDX-License-Identifier: GPL-3.0-or-later
// Where pen input comes from (the Input menu, persisted in QSettings): Qt tablet events (the
// default, handled by SketchView itself), or a raw HID tablet read through hidapi (or any
// TabletDevice: tests use fakes). Also plays .hid recordings into the view as if drawn, and
// records the raw reports of the device in use into a .hid file ("Record input").
//
// Reports from a device arrive on the tablet session's reader thread and are queued to the UI
// thread (TabletLink); there TabletPen maps them onto the view and emits the view's own input
// signals, so they draw, erase and hover exactly as live Qt pen input does. While a raw device
// or a replay is the input, Qt's tablet events on the view are swallowed (the same pen would
// otherwise draw twice); the mouse keeps working.
#pragma once

#include <QObject>
#include <QString>

#include <memory>

#include "sketch/tablet/tablet_device.h"
#include "tablet_input_pen.h"
#include "tablet_input_playback.h"

namespace sketch::gui {

class SketchView;
class TabletLink;
class HidRecorder;

enum class InputSource { qt_tablet, hid_device };

class TabletInput : public QObject {
  Q_OBJECT
 public:
  explicit TabletInput(SketchView& view, QObject* parent = nullptr);
  ~TabletInput() override;  ///< stops reading; an unfinished recording is written

  InputSource source() const;
  /// The device in use ("" for Qt tablet events).
  QString device_name() const;
  /// Why the last call returning false failed.
  const QString& last_error() const { return error_; }

  /// Back to Qt tablet events (ends a recording). Persisted.
  void use_qt_events();
  /// Opens a hidapi device and reads it. Persisted (path and vendor:product). False (with a
  /// message saying what to do, e.g. about permissions) when it cannot be used.
  bool use_hid_device(const tablet::TabletDeviceInfo& info);
  /// Reads any device (a fake, a RecordingDevice); not persisted.
  bool use_device(std::unique_ptr<tablet::TabletDevice> device, const QString& name);
  /// Applies the persisted choice: reopens the saved HID device if it is there (matched by
  /// vendor:product, preferring the same path), else stays on Qt tablet events with a message.
  void restore_settings();

  /// Plays a recording into the view. False (with last_error()) for a bad file.
  bool replay_file(const QString& path, PlaybackSpeed speed = PlaybackSpeed::realtime);
  bool replay(tablet::HidRecording recording, PlaybackSpeed speed, const QString& name);
  void stop_replay();
  bool replaying() const;

  /// Recording needs raw reports: a HID device must be the input (why not, otherwise).
  bool can_record(QString* why = nullptr) const;
  bool start_recording(const QString& path);
  /// Writes the file into place. False (with last_error()) when that fails.
  bool stop_recording();
  bool recording() const { return recorder_ != nullptr; }
  QString recording_path() const;
  /// Reports written to the recording in progress so far.
  std::size_t recorded_reports() const;

  TabletPen& pen() { return pen_; }

 signals:
  /// For the status bar.
  void message(const QString& text, int timeout_ms);
  /// The source, replay or recording state changed (menus update their checks).
  void state_changed();
  void replay_finished();
  /// The device went away: the stroke in progress was finished and kept, the recording written,
  /// and the input is back to Qt tablet events.
  void device_lost(const QString& message);

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  bool fail(const QString& error);
  void close_link();
  void on_link_lost(const QString& why);
  void on_replay_done();

  SketchView& view_;
  TabletPen pen_;
  std::unique_ptr<TabletLink> link_;
  std::unique_ptr<HidPlayback> playback_;
  std::shared_ptr<HidRecorder> recorder_;
  QString error_;
};

}  // namespace sketch::gui
