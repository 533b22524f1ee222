// SPDX-License-Identifier: GPL-3.0-or-later
#include "tablet_input.h"

#include <QEvent>
#include <QFileInfo>
#include <QSettings>

#include "common/hidapi_device.h"
#include "sketch/tablet/hid_error.h"
#include "sketch_view.h"
#include "tablet_input_access.h"
#include "tablet_input_link.h"
#include "tablet_input_recorder.h"

namespace sketch::gui {

using namespace sketch::tablet;

namespace {

constexpr int message_ms = 8000;

namespace keys {
const char* source = "input/source";  // "qt" or "hid"
const char* hid_path = "input/hid_path";
const char* hid_vendor = "input/hid_vendor";
const char* hid_product = "input/hid_product";
const char* hid_name = "input/hid_name";
}  // namespace keys

}  // namespace

TabletInput::TabletInput(SketchView& view, QObject* parent)
    : QObject(parent), view_(view), pen_(view) {
  view_.installEventFilter(this);
}

TabletInput::~TabletInput() {
  // Quietly: the window is going away, so nothing may reach the view's listeners now.
  if (playback_) playback_->stop();
  if (link_) link_->stop();
  if (recorder_) {
    try {
      recorder_->stop();
    } catch (const std::exception&) {
    }
  }
}

InputSource TabletInput::source() const {
  return link_ ? InputSource::hid_device : InputSource::qt_tablet;
}

QString TabletInput::device_name() const {
  return link_ ? link_->name() : QString();
}

bool TabletInput::fail(const QString& error) {
  error_ = error;
  emit message(error, message_ms);
  return false;
}

void TabletInput::close_link() {
  if (!link_) return;
  if (recording()) stop_recording();
  link_->stop();
  if (!replaying()) pen_.finish();
  // Reports already queued to the link are dropped; it may be delivering one right now (the
  // unplug message), so it goes later.
  link_->on_report = nullptr;
  link_->on_lost = nullptr;
  link_.release()->deleteLater();
}

void TabletInput::use_qt_events() {
  close_link();
  QSettings().setValue(keys::source, "qt");
  emit message(tr("Input: Qt tablet events"), message_ms);
  emit state_changed();
}

bool TabletInput::use_device(std::unique_ptr<TabletDevice> device, const QString& name) {
  close_link();
  auto link = std::make_unique<TabletLink>(std::move(device), name);
  try {
    link->start();
  } catch (const TabletError& e) {
    emit state_changed();
    return fail(tr("Cannot use %1: %2").arg(name, QString::fromUtf8(e.what())));
  }
  link->on_report = [this](const TabletReport& r) {
    if (!replaying()) pen_.feed(r);
  };
  link->on_lost = [this](const QString& why) { on_link_lost(why); };
  link_ = std::move(link);
  if (!replaying()) pen_.set_map(link_->map());
  emit message(tr("Input: %1 (raw HID)").arg(name), message_ms);
  emit state_changed();
  return true;
}

bool TabletInput::use_hid_device(const TabletDeviceInfo& info) {
  const QString path = QString::fromStdString(info.path);
  const QString name =
      QString::fromStdString(info.name()).isEmpty() ? path : QString::fromStdString(info.name());
  std::unique_ptr<TabletDevice> device;
  try {
    device = app::open_hid_device(info.path);
  } catch (const TabletError& e) {
    QString text = tr("Cannot open %1 (%2): %3").arg(name, path, QString::fromUtf8(e.what()));
    if (!hidraw_accessible(path)) text += "\n" + hid_permission_advice(info.vendor_id);
    emit state_changed();
    return fail(text);
  }
  if (!use_device(std::move(device), name)) return false;
  QSettings s;
  s.setValue(keys::source, "hid");
  s.setValue(keys::hid_path, path);
  s.setValue(keys::hid_vendor, int(info.vendor_id));
  s.setValue(keys::hid_product, int(info.product_id));
  s.setValue(keys::hid_name, name);
  return true;
}

void TabletInput::restore_settings() {
  QSettings s;
  if (s.value(keys::source, "qt").toString() != "hid") return;
  const QString path = s.value(keys::hid_path).toString();
  const int vendor = s.value(keys::hid_vendor, -1).toInt();
  const int product = s.value(keys::hid_product, -1).toInt();
  const QString name = s.value(keys::hid_name, path).toString();
  std::vector<TabletDeviceInfo> devices;
  try {
    devices = app::enumerate_hid_devices(true);
  } catch (const TabletError&) {
  }
  const TabletDeviceInfo* match = nullptr;
  for (const TabletDeviceInfo& d : devices) {
    if (d.vendor_id != vendor || d.product_id != product) continue;
    if (!match || QString::fromStdString(d.path) == path) match = &d;
  }
  if (!match) {
    fail(tr("The pen tablet %1 (%2:%3) is not connected; using Qt tablet events. Input > Raw "
            "HID device… reconnects it.")
             .arg(name)
             .arg(vendor, 4, 16, QChar('0'))
             .arg(product, 4, 16, QChar('0')));
    return;
  }
  use_hid_device(*match);
}

void TabletInput::on_link_lost(const QString& why) {
  const QString name = link_ ? link_->name() : QString();
  QString text = tr("The pen tablet %1 was disconnected (%2).").arg(name, why);
  if (pen_.in_stroke() && !replaying()) text += tr(" The stroke in progress was kept.");
  if (recording()) {
    const QString path = recording_path();
    if (stop_recording()) text += tr(" The recording was saved to %1.").arg(path);
  }
  close_link();  // finishes the stroke in progress: nothing is lost
  text += tr(" Input is back to Qt tablet events; Input > Raw HID device… reconnects.");
  emit message(text, 0);
  emit device_lost(text);
  emit state_changed();
}

bool TabletInput::replay_file(const QString& path, PlaybackSpeed speed) {
  HidRecording rec;
  try {
    rec = read_hid_recording_file(path.toStdString());
  } catch (const ParseError& e) {
    return fail(tr("Cannot replay: %1").arg(QString::fromUtf8(e.what())));
  }
  return replay(std::move(rec), speed, QFileInfo(path).fileName());
}

bool TabletInput::replay(HidRecording recording, PlaybackSpeed speed, const QString& name) {
  stop_replay();
  try {
    playback_ = std::make_unique<HidPlayback>(std::move(recording), speed);
  } catch (const TabletError& e) {
    return fail(tr("Cannot replay %1: %2").arg(name, QString::fromUtf8(e.what())));
  }
  pen_.set_map(playback_->map());
  playback_->on_report = [this](const TabletReport& r) { pen_.feed(r); };
  connect(playback_.get(), &HidPlayback::finished, this, &TabletInput::on_replay_done);
  playback_->start();
  emit message(tr("Replaying %1 (%2 reports)…").arg(name).arg(playback_->recording().events.size()),
               message_ms);
  emit state_changed();
  return true;
}

void TabletInput::stop_replay() {
  if (!playback_) return;
  playback_->stop();
  pen_.finish();
  playback_.release()->deleteLater();  // we may be inside its timer callback
  if (link_) pen_.set_map(link_->map());
  emit state_changed();
}

void TabletInput::on_replay_done() {
  const std::size_t n = playback_ ? playback_->delivered() : 0;
  stop_replay();
  emit message(tr("Replay finished (%1 reports)").arg(n), message_ms);
  emit replay_finished();
}

bool TabletInput::replaying() const {
  return playback_ && playback_->running();
}

bool TabletInput::can_record(QString* why) const {
  if (link_) return true;
  if (why)
    *why =
        tr("Recording writes the raw HID reports of a tablet: choose Input > Raw HID device… "
           "first. Qt tablet events carry no raw reports.");
  return false;
}

bool TabletInput::start_recording(const QString& path) {
  QString why;
  if (!can_record(&why)) return fail(why);
  if (recording()) stop_recording();
  try {
    recorder_ = std::make_shared<HidRecorder>(path.toStdString(), link_->header());
  } catch (const std::exception& e) {
    return fail(tr("Cannot record: %1").arg(QString::fromUtf8(e.what())));
  }
  link_->tap().set_recorder(recorder_);
  emit message(tr("Recording %1 to %2").arg(link_->name(), path), message_ms);
  emit state_changed();
  return true;
}

bool TabletInput::stop_recording() {
  if (!recorder_) return true;
  if (link_) link_->tap().set_recorder(nullptr);
  const std::shared_ptr<HidRecorder> recorder = std::move(recorder_);
  recorder_.reset();
  bool ok = true;
  try {
    recorder->stop();
    emit message(tr("Recorded %1 reports to %2")
                     .arg(recorder->reports())
                     .arg(QString::fromStdString(recorder->path())),
                 message_ms);
  } catch (const std::exception& e) {
    ok = fail(tr("Recording failed: %1").arg(QString::fromUtf8(e.what())));
  }
  emit state_changed();
  return ok;
}

QString TabletInput::recording_path() const {
  return recorder_ ? QString::fromStdString(recorder_->path()) : QString();
}

std::size_t TabletInput::recorded_reports() const {
  return recorder_ ? recorder_->reports() : 0;
}

bool TabletInput::eventFilter(QObject* watched, QEvent* event) {
  if (watched == &view_ && (link_ || replaying())) {
    switch (event->type()) {
      case QEvent::TabletPress:
      case QEvent::TabletMove:
      case QEvent::TabletRelease:
        event->accept();  // the raw device (or the replay) is the pen now
        return true;
      default:
        break;
    }
  }
  return QObject::eventFilter(watched, event);
}

}  // namespace sketch::gui
