// SPDX-License-Identifier: GPL-3.0-or-later
#include "document_files.h"

#include <QCoreApplication>
#include <QFileDialog>
#include <QFileInfo>
#include <QMenu>
#include <QMessageBox>
#include <QSettings>
#include <QWidget>

#include <cstdio>
#include <filesystem>

#include "document_commands.h"
#include "recovery_document_lock.h"
#include "recovery_files.h"
#include "recovery_prompt.h"
#include "scan_jobs.h"
#include "session.h"
#include "sketch/document/exports.h"
#include "sketch/geometry/plane_construction.h"
#include "sketch/mesh/content_hash.h"

namespace sketch::gui {
namespace {

constexpr int kMaxRecent = 8;

bool no_dialogs() {
  return qEnvironmentVariableIsSet("SKETCH3D_NO_DIALOGS");
}

}  // namespace

DocumentMesh DocumentFiles::document_mesh(const QString& path) {
  DocumentMesh m;
  m.path = std::filesystem::absolute(path.toStdString());
  try {
    m.hash = file_content_hash(m.path);
  } catch (const std::exception& e) {
    m.hash.clear();
    emit message(tr("%1; the document will not notice if this mesh changes").arg(e.what()));
  }
  return m;
}

DocumentFiles::DocumentFiles(Session& session, ScanJobs& jobs, QWidget* window)
    : QObject(window), session_(session), jobs_(jobs), window_(window) {
  slot_ = RecoverySlot::create(recovery_folder());
  if (!slot_->locked())
    qWarning("sketch3d: autosave is off: cannot lock a recovery file in %s",
             qPrintable(recovery_folder()));
  connect(session_.undo_stack(), &QUndoStack::indexChanged, this,
          [this] { changed_since_autosave_ = true; });
  autosave_timer_.setInterval(autosave_interval_ms());
  connect(&autosave_timer_, &QTimer::timeout, this, &DocumentFiles::autosave);
  autosave_timer_.start();
  connect(qApp, &QCoreApplication::aboutToQuit, this, &DocumentFiles::keep_restored_work);
}

// The session may already be gone here (it is the window's member): only our own state is used.
// A restore that never finished leaves its orphan as it was (restoring_ just unlocks).
DocumentFiles::~DocumentFiles() {
  if (!keep_slot_) slot_->remove();
}

void DocumentFiles::error(const QString& title, const QString& text) {
  emit message(text);
  if (scripted_ || no_dialogs()) {
    qWarning("%s: %s", qPrintable(title), qPrintable(text));
    return;
  }
  QMessageBox::warning(window_, title, text);
}

void DocumentFiles::warn_about(const std::vector<LoadedScan>& scans) {
  for (const LoadedScan& scan : scans) {
    if (scan.warning.empty()) continue;
    const QString text = QString::fromStdString(scan.path + ": " + scan.warning);
    emit message(text);
    if (scripted_ || no_dialogs()) {
      std::fprintf(stderr, "sketch3d: warning: %s\n", qPrintable(text));
      continue;
    }
    auto* box = new QMessageBox(QMessageBox::Warning, tr("Mesh loaded with a warning"), text,
                                QMessageBox::Ok, window_);
    box->setAttribute(Qt::WA_DeleteOnClose);
    box->setModal(false);
    box->show();
  }
}

QString DocumentFiles::take_document_path(const QString& path) {
  if (path.isEmpty()) {
    lock_.reset();
    slot_->set_document({});
    return {};
  }
  if (!lock_ || lock_->key() != document_key(path)) {
    auto lock = std::make_unique<DocumentLock>(path);
    if (lock->state() == DocumentLock::State::open_elsewhere) {
      const qint64 pid = lock->owner_pid();
      error(tr("Document already open"),
            tr("%1 is already open in another sketch3d window%2. It is opened here as an untitled "
               "copy: Save asks for a new name, so neither window overwrites the other's work.")
                .arg(path, pid > 0 ? tr(" (process %1)").arg(pid) : QString()));
      lock_.reset();
      slot_->set_document({});
      return {};
    }
    lock_ = std::move(lock);  // or unavailable: then nothing can tell, and the path is kept
  }
  slot_->set_document(path);
  return path;
}

void DocumentFiles::new_document(const QStringList& meshes, const QString& path, bool with_plane) {
  jobs_.load(meshes, [this, meshes, path, with_plane](ScanJobResult r) {
    if (r.cancelled) return;
    warn_about(r.scans);
    if (!r.error.isEmpty()) {
      error(tr("Cannot open mesh"), r.error);
      emit load_failed(r.error);
    }
    Document doc;
    for (int i = 0; i < static_cast<int>(r.scans.size()); ++i)
      doc.meshes.push_back(document_mesh(meshes[i]));
    std::vector<LoadedScan> scans = std::move(r.scans);
    slot_->clear();  // the previous document's changes were saved or given up
    restored_ = false;
    session_.reset(std::move(doc), std::move(scans), take_document_path(path));
    if (with_plane) {
      std::vector<DocumentPlane> planes{{default_plane(session_.bounds()), nullptr}};
      session_.set_planes(planes);
    }
    emit opened();
  });
}

void DocumentFiles::open(const QString& path, const QStringList& extra_meshes,
                         const QString& save_path) {
  open_document(path, extra_meshes, save_path, false);
}

void DocumentFiles::open_document(const QString& path, const QStringList& extra_meshes,
                                  const QString& save_path, bool restoring) {
  // A restore that fails leaves the orphan where it is, for the next start.
  auto give_up_restore = [this, restoring] {
    if (!restoring || !restoring_) return;
    std::fprintf(stderr, "sketch3d: could not restore %s; it is kept at %s\n",
                 qPrintable(recovery_description(*restoring_)),
                 qPrintable(restoring_->autosave_path()));
    restoring_.reset();
    emit recovery_failed();
  };
  Document doc;
  try {
    doc = load_document(path.toStdString());
  } catch (const std::exception& e) {
    error(tr("Cannot open document"), QString::fromStdString(e.what()));
    if (!restoring) emit load_failed(QString::fromStdString(e.what()));
    give_up_restore();
    return;
  }
  for (const std::string& w : check_mesh_files(doc))
    error(tr("Mesh changed or missing"), QString::fromStdString(w));
  QStringList meshes;
  for (const DocumentMesh& m : doc.meshes)
    meshes << QString::fromStdString(m.path.string());
  for (const QString& m : extra_meshes) {
    doc.meshes.push_back(document_mesh(m));
    meshes << m;
  }
  auto shared = std::make_shared<Document>(std::move(doc));
  const QString target = restoring || !save_path.isEmpty() ? save_path : path;
  jobs_.load(meshes, [this, shared, path, target, restoring, give_up_restore](ScanJobResult r) {
    if (r.cancelled) return give_up_restore();  // the open document stays as it was
    if (!r.error.isEmpty()) {
      error(tr("Cannot open document"), tr("%1: %2").arg(path, r.error));
      if (!restoring) emit load_failed(tr("%1: %2").arg(path, r.error));
      return give_up_restore();
    }
    warn_about(r.scans);
    if (restoring && restoring_) {
      slot_->remove();  // this window adopts the orphan's slot, autosave and all
      slot_ = std::move(restoring_);
    } else {
      slot_->clear();  // the previous document's changes were saved or given up
    }
    const QString saved_at = take_document_path(target);
    session_.reset(std::move(*shared), std::move(r.scans), saved_at);
    restored_ = restoring;
    if (restoring) {
      session_.undo_stack()->resetClean();  // restored work is unsaved until saved
      changed_since_autosave_ = false;      // the autosave is this very document
      const QString text = tr("Restored %1").arg(recovery_description(*slot_));
      emit message(text);
      std::fprintf(stderr, "sketch3d: %s (kept at %s until saved)\n", qPrintable(text),
                   qPrintable(slot_->autosave_path()));
    }
    if (!saved_at.isEmpty()) remember(saved_at);
    emit opened();
  });
}

void DocumentFiles::restore(std::unique_ptr<RecoverySlot> orphan) {
  const QString autosave = orphan->autosave_path(), document = orphan->document();
  restoring_ = std::move(orphan);
  open_document(autosave, {}, document, true);
}

bool DocumentFiles::offer_recovery(const QString& document, RecoveryMode mode) {
  const QString key = document.isEmpty() ? QString() : document_key(document);
  const bool scripted = scripted_ || no_dialogs();
  if (mode == RecoveryMode::ask && scripted) mode = RecoveryMode::report;
  bool restoring = false;
  int kept = 0;
  for (std::unique_ptr<RecoverySlot>& orphan : claim_orphans(recovery_folder())) {
    const bool wanted =
        key.isEmpty() || (!orphan->document().isEmpty() && document_key(orphan->document()) == key);
    QString kept_because;
    if (restoring) {
      kept_because = tr("one sketch is restored at a time");
    } else if (!wanted) {
      kept_because = tr("it is offered when sketch3d starts without a document");
    } else if (mode == RecoveryMode::report) {
      kept_because = scripted ? tr("not offered in a scripted run")
                              : tr("not offered when sketch3d starts with meshes only");
    } else {
      const RecoveryChoice choice =
          mode == RecoveryMode::restore ? RecoveryChoice::restore : ask_recovery(window_, *orphan);
      if (choice == RecoveryChoice::restore) {
        restoring = true;
        restore(std::move(orphan));
        continue;
      }
      if (choice == RecoveryChoice::discard) {
        orphan->remove();
        continue;
      }
      kept_because = tr("kept for later");
    }
    ++kept;
    std::fprintf(stderr,
                 "sketch3d: a recovery file from a crashed session is kept at %s (%s); %s\n",
                 qPrintable(orphan->autosave_path()), qPrintable(recovery_description(*orphan)),
                 qPrintable(kept_because));
  }
  if (kept > 0)
    emit message(tr("%n autosaved sketch(es) from crashed sessions kept in %1", nullptr, kept)
                     .arg(recovery_folder()));
  return restoring;
}

void DocumentFiles::add_mesh(const QString& path) {
  jobs_.load({path}, [this, path](ScanJobResult r) {
    if (r.cancelled) return;
    if (!r.error.isEmpty() || r.scans.empty()) {
      error(tr("Cannot open mesh"), r.error);
      emit load_failed(r.error);
      return;
    }
    warn_about(r.scans);
    session_.undo_stack()->push(
        new AddMeshCommand(session_, std::move(r.scans[0]), document_mesh(path)));
  });
}

bool DocumentFiles::save() {
  if (session_.path().isEmpty()) return save_as();
  try {
    session_.save(session_.path());
  } catch (const std::exception& e) {
    error(tr("Cannot save"), QString::fromStdString(e.what()));
    return false;
  }
  remember(session_.path());
  remove_recovery();
  emit message(tr("Saved %1").arg(session_.path()));
  return true;
}

bool DocumentFiles::save_as() {
  const QString path = QFileDialog::getSaveFileName(window_, tr("Save sketch"), session_.path(),
                                                    tr("sketch3d documents (*.sketch.json)"));
  return !path.isEmpty() && save_to(path);
}

bool DocumentFiles::save_to(QString path) {
  if (!path.endsWith(".sketch.json")) path += ".sketch.json";
  std::unique_ptr<DocumentLock> lock;
  if (!lock_ || lock_->key() != document_key(path)) {
    lock = std::make_unique<DocumentLock>(path);
    if (lock->state() == DocumentLock::State::open_elsewhere) {
      error(tr("Cannot save"),
            tr("%1 is open in another sketch3d window; save under another name.").arg(path));
      return false;
    }
  }
  try {
    session_.save(path);
  } catch (const std::exception& e) {
    error(tr("Cannot save"), QString::fromStdString(e.what()));
    return false;
  }
  if (lock) lock_ = std::move(lock);
  slot_->set_document(path);
  remember(path);
  remove_recovery();
  emit message(tr("Saved %1").arg(path));
  return true;
}

void DocumentFiles::export_curves() {
  QString filter;
  const QString path = QFileDialog::getSaveFileName(
      window_, tr("Export curves"), QString(),
      tr("VTK PolyData (*.vtp);;Wavefront OBJ (*.obj);;CSV (*.csv);;3D Slicer markups "
         "(*.mrk.json)"),
      &filter);
  if (path.isEmpty()) return;
  try {
    export_document(session_.document(), path.toStdString(), export_format_of(path.toStdString()));
    emit message(tr("Exported %1").arg(path));
  } catch (const std::exception& e) {
    error(tr("Cannot export"), QString::fromStdString(e.what()));
  }
}

void DocumentFiles::open_dialog() {
  if (!may_close()) return;
  const QString path = QFileDialog::getOpenFileName(window_, tr("Open sketch"), QString(),
                                                    tr("sketch3d documents (*.sketch.json)"));
  if (!path.isEmpty()) open(path);
}

void DocumentFiles::open_mesh_dialog() {
  const QString path = QFileDialog::getOpenFileName(
      window_, tr("Open mesh"), QString(),
      tr("Meshes (*.ply *.obj *.stl *.vtp *.vtk *.off);;All files (*)"));
  if (!path.isEmpty()) add_mesh(path);
}

bool DocumentFiles::may_close() {
  if (!session_.modified()) return true;
  if (no_dialogs()) return true;
  const auto answer = QMessageBox::question(
      window_, tr("Unsaved changes"), tr("Save the changes to this sketch first?"),
      QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, QMessageBox::Save);
  if (answer == QMessageBox::Cancel) return false;
  if (answer == QMessageBox::Save) return save();
  return true;
}

void DocumentFiles::remember(const QString& path) {
  QSettings settings;
  QStringList recent = settings.value("recent").toStringList();
  const QString abs = QFileInfo(path).absoluteFilePath();
  recent.removeAll(abs);
  recent.prepend(abs);
  while (recent.size() > kMaxRecent)
    recent.removeLast();
  settings.setValue("recent", recent);
}

void DocumentFiles::fill_recent_menu(QMenu* menu) {
  menu->clear();
  const QStringList recent = QSettings().value("recent").toStringList();
  for (const QString& path : recent) {
    menu->addAction(QFileInfo(path).fileName(), this,
                    [this, path] {
                      if (may_close()) open(path);
                    })
        ->setToolTip(path);
  }
  menu->setEnabled(!recent.isEmpty());
}

QString DocumentFiles::recovery_path() const {
  return slot_->autosave_path();
}

void DocumentFiles::autosave() {
  if (!slot_->locked()) return;
  if (!session_.modified()) {
    slot_->clear();  // back to what is on disk (undone, or saved elsewhere)
    return;
  }
  if (!changed_since_autosave_ && slot_->has_autosave()) return;
  try {
    slot_->write(session_.document());
    changed_since_autosave_ = false;
  } catch (const std::exception& e) {
    emit message(tr("Autosave failed: %1").arg(e.what()));
  }
}

void DocumentFiles::remove_recovery() {
  slot_->clear();
  restored_ = false;
  changed_since_autosave_ = false;
}

void DocumentFiles::keep_restored_work() {
  if (!restored_ || !slot_->locked()) return;
  changed_since_autosave_ = true;  // whatever the scripted run did to it is kept too
  autosave();
  keep_slot_ = true;
  std::fprintf(stderr,
               "sketch3d: the restored sketch was not saved; it stays at %s for the next start\n",
               qPrintable(slot_->autosave_path()));
}

}  // namespace sketch::gui
