// SPDX-License-Identifier: GPL-3.0-or-later
#include "annotation_import.h"

#include <QFileDialog>
#include <QFileInfo>
#include <QMessageBox>

#include "annotation_commands.h"
#include "session.h"
#include "sketch/document/interop.h"
#include "sketch/io/parse_error.h"

namespace sketch::gui {
namespace {

bool no_dialogs() {
  return qEnvironmentVariableIsSet("SKETCH3D_NO_DIALOGS");
}

}  // namespace

AnnotationImport::AnnotationImport(Session& session, QWidget* window)
    : QObject(window), session_(session), window_(window) {}

void AnnotationImport::import_dialog() {
  const QString path = no_dialogs()
                           ? qEnvironmentVariable("SKETCH3D_IMPORT")
                           : QFileDialog::getOpenFileName(
                                 window_, tr("Import annotations"), QString(),
                                 tr("Annotations (*.mrk.json *.json *.pp);;3D Slicer markups "
                                    "(*.mrk.json *.json);;MeshLab picked points (*.pp)"));
  if (!path.isEmpty()) import_file(path);
}

bool AnnotationImport::import_file(const QString& path) {
  Document copy = session_.document();
  ImportReport report;
  try {
    report = import_annotations(copy, session_.scene(), path.toStdString());
  } catch (const std::exception& e) {  // ParseError, or a file that cannot be opened
    const QString text = QString::fromStdString(e.what());
    emit message(tr("Cannot import: %1").arg(text));
    if (no_dialogs())
      qWarning("Cannot import: %s", qPrintable(text));
    else
      QMessageBox::warning(window_, tr("Cannot import"), text);
    return false;
  }
  ImportedParts after{std::move(copy.curves), std::move(copy.markups), std::move(copy.categories),
                      copy.next_id, std::move(copy.unit)};
  session_.undo_stack()->push(new ImportCommand(session_, std::move(after),
                                                tr("Import %1").arg(QFileInfo(path).fileName())));
  summary_ = QString::fromStdString(report.summary()).trimmed();
  const QString first = summary_.section('\n', 0, 0);
  emit message(tr("Imported %1: %2").arg(QFileInfo(path).fileName(), first));
  if (report.flagged > 0 && !no_dialogs())
    QMessageBox::information(window_, tr("Imported with flagged points"), summary_);
  return true;
}

}  // namespace sketch::gui
