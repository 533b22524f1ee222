// SPDX-License-Identifier: GPL-3.0-or-later
// File › Import annotations…: a 3D Slicer markups file (.mrk.json) or MeshLab picked points
// (.pp) read onto the loaded meshes, as one undoable step. Points are snapped to the surface and
// the residuals reported; points farther than the limit are flagged, not moved silently. A file
// that cannot be read says why, naming it, and leaves the document as it was.
#pragma once

#include <QObject>
#include <QString>

class QWidget;

namespace sketch::gui {

class Session;

class AnnotationImport : public QObject {
  Q_OBJECT
 public:
  AnnotationImport(Session& session, QWidget* window);

  /// Asks for a file (without dialogs, SKETCH3D_NO_DIALOGS: reads SKETCH3D_IMPORT) and imports it.
  void import_dialog();
  /// Imports `path`; false (with a message, and a warning box unless without dialogs) when it
  /// cannot be read. The summary of what was snapped is last_summary().
  bool import_file(const QString& path);
  const QString& last_summary() const { return summary_; }

 signals:
  void message(const QString& text);

 private:
  Session& session_;
  QWidget* window_;
  QString summary_;
};

}  // namespace sketch::gui
