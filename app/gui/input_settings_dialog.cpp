// SPDX-License-Identifier: GPL-3.0-or-later
#include "input_settings_dialog.h"

#include <QDialogButtonBox>
#include <QLabel>
#include <QListWidget>
#include <QPushButton>
#include <QVBoxLayout>

#include "common/hidapi_device.h"
#include "sketch/tablet/hid_error.h"
#include "tablet_input_access.h"

namespace sketch::gui {

HidDeviceDialog::HidDeviceDialog(QWidget* parent)
    : QDialog(parent),
      problem_(new QLabel),
      list_(new QListWidget),
      buttons_(new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel)) {
  setWindowTitle(tr("Raw HID pen tablet"));
  auto* layout = new QVBoxLayout(this);
  layout->addWidget(new QLabel(tr("Pen tablets (HID digitizers) read directly through hidapi:")));
  layout->addWidget(list_);
  problem_->setWordWrap(true);
  problem_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  layout->addWidget(problem_);
  QPushButton* again = buttons_->addButton(tr("&Refresh"), QDialogButtonBox::ActionRole);
  layout->addWidget(buttons_);
  connect(again, &QPushButton::clicked, this, &HidDeviceDialog::refresh);
  connect(buttons_, &QDialogButtonBox::accepted, this, &QDialog::accept);
  connect(buttons_, &QDialogButtonBox::rejected, this, &QDialog::reject);
  connect(list_, &QListWidget::itemDoubleClicked, this, &QDialog::accept);
  connect(list_, &QListWidget::currentRowChanged, this,
          [this](int row) { buttons_->button(QDialogButtonBox::Ok)->setEnabled(row >= 0); });
  resize(560, 320);
  refresh();
}

void HidDeviceDialog::refresh() {
  QString error;
  devices_.clear();
  try {
    devices_ = app::enumerate_hid_devices(true);
  } catch (const tablet::TabletError& e) {
    error = QString::fromUtf8(e.what());
  }
  list_->clear();
  for (const auto& d : devices_)
    list_->addItem(hid_device_label(d));
  const QString text = hid_devices_problem(devices_, error);
  problem_->setText(text);
  problem_->setVisible(!text.isEmpty());
  if (!devices_.empty()) list_->setCurrentRow(0);
  buttons_->button(QDialogButtonBox::Ok)->setEnabled(!devices_.empty());
}

std::optional<tablet::TabletDeviceInfo> HidDeviceDialog::selected() const {
  const int row = list_->currentRow();
  if (row < 0 || row >= int(devices_.size())) return std::nullopt;
  return devices_[std::size_t(row)];
}

QString HidDeviceDialog::problem() const {
  return problem_->text();
}

}  // namespace sketch::gui
