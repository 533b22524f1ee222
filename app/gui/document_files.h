// File handling for the main window: New, Open, Open mesh, Save (Ctrl+S saves a document that
// has a path without asking), Save As, recent files, exports, autosave and crash recovery.
// Errors are shown naming the file; the open document is never lost to a failed open.
#pragma once

#include <QObject>
#include <QString>
#include <QStringList>
#include <QTimer>

class QMenu;
class QWidget;

namespace sketch::gui {

class Session;
class ScanJobs;

class DocumentFiles : public QObject {
  Q_OBJECT
 public:
  DocumentFiles(Session& session, ScanJobs& jobs, QWidget* window);

  /// A new document with these meshes; `path` (may be empty) is where Ctrl+S will save.
  void new_document(const QStringList& meshes, const QString& path, bool default_plane);
  /// Opens a document and its meshes, plus `extra_meshes`, in the background. `save_path`
  /// (default: `path`) is where Ctrl+S will save it.
  void open(const QString& path, const QStringList& extra_meshes = {},
            const QString& save_path = {});
  void add_mesh(const QString& path);

  bool save();  ///< false when cancelled or failed
  bool save_as();
  void export_curves();
  void open_dialog();
  void open_mesh_dialog();
  /// Asks to save unsaved changes; false means "do not close".
  bool may_close();

  void fill_recent_menu(QMenu* menu);
  /// Offers the autosaved recovery file after a crash; true when it was restored.
  bool offer_recovery();
  void remove_recovery();
  static QString recovery_path();

 signals:
  void opened();  ///< a document (and its meshes) replaced the previous one
  void message(const QString& text);

 private:
  void remember(const QString& path);
  void autosave();
  void error(const QString& title, const QString& text);

  Session& session_;
  ScanJobs& jobs_;
  QWidget* window_;
  QTimer autosave_timer_;
};

}  // namespace sketch::gui
