// SPDX-License-Identifier: GPL-3.0-or-later
// File handling for the main window: New, Open, Open mesh, Save (Ctrl+S saves a document that
// has a path without asking), Save As, recent files, exports, autosave and crash recovery.
// Errors are shown naming the file; the open document is never lost to a failed open.
// Autosave and recovery: this window's own recovery slot (recovery_files.h) gets the modified
// document every autosave_interval_ms(); saving, or giving up the changes, removes only that
// slot's autosave. A document open in another window is opened as an untitled copy
// (recovery_document_lock.h).
#pragma once

#include <QObject>
#include <QString>
#include <QStringList>
#include <QTimer>

#include <memory>
#include <vector>

class QMenu;
class QWidget;

namespace sketch {
struct DocumentMesh;
}

namespace sketch::gui {

class Session;
class ScanJobs;
struct LoadedScan;
class RecoverySlot;
class DocumentLock;

class DocumentFiles : public QObject {
  Q_OBJECT
 public:
  DocumentFiles(Session& session, ScanJobs& jobs, QWidget* window);
  /// Removes this window's recovery files, unless they hold restored work that was neither
  /// saved nor given up (a scripted run that quit): those stay for the next start.
  ~DocumentFiles() override;

  /// Scripted runs (--quit, --screenshot, --save, --replay, --replay-hid) never show a dialog
  /// by themselves: errors and recovery notes go to stderr.
  void set_scripted(bool scripted) { scripted_ = scripted; }

  /// A new document with these meshes; `path` (may be empty) is where Ctrl+S will save.
  void new_document(const QStringList& meshes, const QString& path, bool default_plane);
  /// Opens a document and its meshes, plus `extra_meshes`, in the background. `save_path`
  /// (default: `path`) is where Ctrl+S will save it.
  void open(const QString& path, const QStringList& extra_meshes = {},
            const QString& save_path = {});
  void add_mesh(const QString& path);

  bool save();  ///< false when cancelled or failed
  bool save_as();
  /// Save As without the dialog; false (with a message) when it failed.
  bool save_to(QString path);
  void export_curves();
  void open_dialog();
  void open_mesh_dialog();
  /// Asks to save unsaved changes; false means "do not close".
  bool may_close();

  void fill_recent_menu(QMenu* menu);
  enum class RecoveryMode {
    ask,      ///< Restore, Discard or Later for each (a scripted run only reports them)
    restore,  ///< the newest is restored without asking (--recover)
    report,   ///< each is only reported on stderr
  };
  /// At start-up: the autosaves that crashed sessions left (orphaned recovery slots) of
  /// `document` (empty: of any document). One at most is restored into this window; every
  /// one not restored or discarded is reported on stderr, with its path, and stays.
  /// True when one is being restored (opened(), or recovery_failed(), follows).
  bool offer_recovery(const QString& document, RecoveryMode mode);
  /// Removes this window's autosave: the document was saved, or its changes given up.
  void remove_recovery();
  /// This window's autosave file (it exists once a modified document has been autosaved).
  QString recovery_path() const;

 signals:
  void opened();  ///< a document (and its meshes) replaced the previous one
  void message(const QString& text);
  /// A document or mesh could not be loaded (`text` names the file and what is wrong; it was
  /// also shown as an error). A new document still opens, with the meshes that did load.
  void load_failed(const QString& text);
  /// A restore that offer_recovery() started failed (the orphan is kept): open something else.
  void recovery_failed();

 private:
  void remember(const QString& path);
  void autosave();
  void error(const QString& title, const QString& text);
  /// The validation warnings of loaded scans (NaN vertices, ...): in the status bar and in a
  /// notice that does not block, or on stderr in scripted runs and without dialogs.
  void warn_about(const std::vector<LoadedScan>& scans);
  void open_document(const QString& path, const QStringList& extra_meshes, const QString& save_path,
                     bool restoring);
  void restore(std::unique_ptr<RecoverySlot> orphan);
  /// Called when a document replaces the open one: locks `path` for this window and returns
  /// it, or returns "" (an untitled copy) when another window has it open.
  QString take_document_path(const QString& path);
  /// At quit: restored work that was not saved gets a last autosave and stays.
  void keep_restored_work();
  DocumentMesh document_mesh(const QString& path);

  Session& session_;
  ScanJobs& jobs_;
  QWidget* window_;
  QTimer autosave_timer_;
  std::unique_ptr<RecoverySlot> slot_;       ///< this window's recovery files
  std::unique_ptr<RecoverySlot> restoring_;  ///< an orphan being loaded into this window
  std::unique_ptr<DocumentLock> lock_;       ///< the open document's path, when it has one
  bool scripted_ = false;
  bool restored_ = false;   ///< the document holds restored work, not saved since
  bool keep_slot_ = false;  ///< leave the recovery files at exit
  bool changed_since_autosave_ = false;
};

}  // namespace sketch::gui
