// SPDX-License-Identifier: GPL-3.0-or-later
#include "tablet_input_access.h"

#include <unistd.h>

#include <QDir>
#include <QFile>
#include <QObject>

namespace sketch::gui {

bool hidraw_accessible(const QString& path) {
  return ::access(QFile::encodeName(path).constData(), R_OK | W_OK) == 0;
}

QStringList hidraw_nodes(const QString& dev_dir) {
  QStringList out;
  const QDir dir(dev_dir);
  for (const QString& n : dir.entryList({"hidraw*"}, QDir::System | QDir::Files, QDir::Name))
    out << dir.filePath(n);
  return out;
}

QStringList inaccessible_hidraw_nodes(const QString& dev_dir) {
  QStringList out;
  for (const QString& p : hidraw_nodes(dev_dir))
    if (!hidraw_accessible(p)) out << p;
  return out;
}

QString hid_permission_advice(std::uint16_t vendor_id) {
  const QString vendor = vendor_id ? QString::asprintf("%04x", vendor_id) : QString("YOUR_VENDOR");
  return QObject::tr(
             "Opening /dev/hidraw* needs permission. Either add a udev rule, e.g. "
             "/etc/udev/rules.d/70-sketch3d-tablet.rules containing\n"
             "  KERNEL==\"hidraw*\", ATTRS{idVendor}==\"%1\", TAG+=\"uaccess\"\n"
             "then run 'sudo udevadm control --reload && sudo udevadm trigger' and replug the "
             "tablet; or make the nodes belong to a group you are in (GROUP=\"plugdev\", "
             "MODE=\"0660\" in such a rule; 'sudo usermod -aG plugdev $USER' or the 'input' "
             "group, then log in again). See docs/tablet.md.")
      .arg(vendor);
}

QString hid_devices_problem(const std::vector<tablet::TabletDeviceInfo>& digitizers,
                            const QString& enumerate_error, const QString& dev_dir) {
  if (!enumerate_error.isEmpty())
    return QObject::tr("Cannot list HID devices: %1").arg(enumerate_error);
  const QStringList nodes = hidraw_nodes(dev_dir);
  const QStringList closed = inaccessible_hidraw_nodes(dev_dir);
  if (digitizers.empty()) {
    QString text = QObject::tr(
        "No pen tablet found: no HID digitizer (usage page 0x0D) is connected. Plug the tablet "
        "in (its driver must be hid-generic or similar, not a vendor driver that hides it).");
    if (nodes.isEmpty())
      text += QObject::tr(
          " There is no /dev/hidraw* device at all (is the hidraw module "
          "loaded?).");
    else if (!closed.isEmpty())
      text += QObject::tr(" %1 of %2 /dev/hidraw* devices cannot be opened by you.\n")
                  .arg(closed.size())
                  .arg(nodes.size()) +
              hid_permission_advice();
    return text;
  }
  for (const auto& d : digitizers)
    if (hidraw_accessible(QString::fromStdString(d.path))) return {};
  return QObject::tr("Found %n pen tablet(s), but you may not open them.\n", "",
                     int(digitizers.size())) +
         hid_permission_advice(digitizers.front().vendor_id);
}

QString hid_device_label(const tablet::TabletDeviceInfo& info) {
  const QString name = QString::fromStdString(info.name());
  QString label = QString("%1 — %2:%3 — %4")
                      .arg(name.isEmpty() ? QObject::tr("(unnamed)") : name)
                      .arg(info.vendor_id, 4, 16, QChar('0'))
                      .arg(info.product_id, 4, 16, QChar('0'))
                      .arg(QString::fromStdString(info.path));
  if (!hidraw_accessible(QString::fromStdString(info.path)))
    label += QObject::tr(" (no permission)");
  return label;
}

}  // namespace sketch::gui
