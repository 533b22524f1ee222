// SPDX-License-Identifier: GPL-3.0-or-later
// Choosing a raw HID pen tablet: the digitizers hidapi enumerates, with names and
// vendor:product ids, and a clear message when there are none or they cannot be opened.
#pragma once

#include <QDialog>

#include <optional>
#include <vector>

#include "sketch/tablet/tablet_device.h"

class QLabel;
class QListWidget;
class QDialogButtonBox;

namespace sketch::gui {

class HidDeviceDialog : public QDialog {
  Q_OBJECT
 public:
  explicit HidDeviceDialog(QWidget* parent = nullptr);

  /// Enumerates again (the Refresh button).
  void refresh();
  /// The chosen device, once accepted.
  std::optional<tablet::TabletDeviceInfo> selected() const;

  const std::vector<tablet::TabletDeviceInfo>& devices() const { return devices_; }
  QString problem() const;

 private:
  std::vector<tablet::TabletDeviceInfo> devices_;
  QLabel* problem_;
  QListWidget* list_;
  QDialogButtonBox* buttons_;
};

}  // namespace sketch::gui
