// SPDX-License-Identifier: GPL-3.0-or-later
#include "recovery_prompt.h"

#include <QCoreApplication>
#include <QFileInfo>
#include <QLocale>
#include <QMessageBox>
#include <QPushButton>

#include "recovery_files.h"

namespace sketch::gui {
namespace {

QString tr(const char* text) {
  return QCoreApplication::translate("sketch3d", text);
}

}  // namespace

RecoveryChoice ask_recovery(QWidget* parent, const RecoverySlot& slot) {
  const QDateTime when = slot.autosaved();
  QString text = tr("sketch3d did not close normally. Restore %1?").arg(recovery_description(slot));
  QString info = tr("Autosaved %1.").arg(QLocale().toString(when, QLocale::ShortFormat));
  const QFileInfo doc(slot.document());
  if (!slot.document().isEmpty() && doc.exists() && doc.lastModified() > when)
    info += " " + tr("The document was saved after this autosave.");
  QMessageBox box(QMessageBox::Question, tr("Recover sketch"), text, QMessageBox::NoButton, parent);
  box.setInformativeText(info + "\n" + tr("Later keeps it for the next start."));
  QPushButton* restore = box.addButton(tr("Restore"), QMessageBox::AcceptRole);
  QPushButton* discard = box.addButton(tr("Discard"), QMessageBox::DestructiveRole);
  QPushButton* later = box.addButton(tr("Later"), QMessageBox::RejectRole);
  box.setDefaultButton(restore);
  box.setEscapeButton(later);
  box.exec();
  if (box.clickedButton() == restore) return RecoveryChoice::restore;
  if (box.clickedButton() == discard) return RecoveryChoice::discard;
  return RecoveryChoice::later;
}

}  // namespace sketch::gui
