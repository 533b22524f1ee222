// SPDX-License-Identifier: GPL-3.0-or-later
#include "tablet_input_menu.h"

#include <QActionGroup>
#include <QFileDialog>
#include <QFileInfo>
#include <QMainWindow>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <QSettings>
#include <QStatusBar>

#include "input_settings_dialog.h"
#include "tablet_input.h"

namespace sketch::gui {

namespace {

const char* last_dir_key = "input/last_hid_dir";

QString last_dir() {
  return QSettings().value(last_dir_key).toString();
}

void remember_dir(const QString& file) {
  QSettings().setValue(last_dir_key, QFileInfo(file).absolutePath());
}

}  // namespace

void add_input_menu(QMainWindow& window, TabletInput& input) {
  QMenu* menu = window.menuBar()->addMenu(QObject::tr("&Input"));
  menu->setToolTipsVisible(true);
  auto* group = new QActionGroup(menu);
  QAction* qt = menu->addAction(QObject::tr("&Qt tablet events (default)"));
  QAction* hid = menu->addAction(QObject::tr("Raw &HID device…"));
  for (QAction* a : {qt, hid}) {
    a->setCheckable(true);
    group->addAction(a);
  }
  menu->addSeparator();
  QAction* replay = menu->addAction(QObject::tr("Re&play .hid file…"));
  QAction* record = menu->addAction(QObject::tr("&Record input…"));

  QObject::connect(qt, &QAction::triggered, &input, [&input] { input.use_qt_events(); });
  QObject::connect(hid, &QAction::triggered, &window, [&window, &input] {
    HidDeviceDialog dialog(&window);
    if (dialog.exec() == QDialog::Accepted) {
      if (const auto d = dialog.selected(); d && !input.use_hid_device(*d))
        QMessageBox::warning(&window, QObject::tr("Raw HID device"), input.last_error());
    }
    emit input.state_changed();  // restores the checks after a cancel
  });
  QObject::connect(replay, &QAction::triggered, &window, [&window, &input] {
    if (input.replaying()) {
      input.stop_replay();
      return;
    }
    const QString path =
        QFileDialog::getOpenFileName(&window, QObject::tr("Replay pen input"), last_dir(),
                                     QObject::tr("hid-recorder files (*.hid);;All files (*)"));
    if (path.isEmpty()) return;
    remember_dir(path);
    input.replay_file(path);
  });
  QObject::connect(record, &QAction::triggered, &window, [&window, &input] {
    if (input.recording()) {
      input.stop_recording();
      return;
    }
    const QString path = QFileDialog::getSaveFileName(&window, QObject::tr("Record pen input"),
                                                      last_dir() + "/sketch3d-input.hid",
                                                      QObject::tr("hid-recorder files (*.hid)"));
    if (path.isEmpty()) return;
    remember_dir(path);
    input.start_recording(path);
  });

  auto update = [&input, qt, hid, replay, record] {
    const bool raw = input.source() == InputSource::hid_device;
    qt->setChecked(!raw);
    hid->setChecked(raw);
    hid->setText(raw ? QObject::tr("Raw &HID device: %1…").arg(input.device_name())
                     : QObject::tr("Raw &HID device…"));
    replay->setText(input.replaying() ? QObject::tr("Stop re&play")
                                      : QObject::tr("Re&play .hid file…"));
    record->setText(input.recording() ? QObject::tr("Stop &recording")
                                      : QObject::tr("&Record input…"));
    QString why;
    const bool can = input.recording() || input.can_record(&why);
    record->setEnabled(can);
    record->setToolTip(can ? QObject::tr("Write the raw HID reports of the tablet to a .hid file")
                           : why);
  };
  QObject::connect(&input, &TabletInput::state_changed, menu, update);
  update();

  QStatusBar* bar = window.statusBar();
  QObject::connect(&input, &TabletInput::message, bar,
                   [bar](const QString& text, int ms) { bar->showMessage(text.simplified(), ms); });
}

}  // namespace sketch::gui
