#include "document_files.h"

#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QMenu>
#include <QMessageBox>
#include <QSettings>
#include <QStandardPaths>
#include <QWidget>

#include <filesystem>

#include "document_commands.h"
#include "scan_jobs.h"
#include "session.h"
#include "sketch/content_hash.h"
#include "sketch/exports.h"

namespace sketch::gui {
namespace {

constexpr int kMaxRecent = 8;
constexpr int kAutosaveMs = 60'000;

DocumentPlane default_plane(const WorldBounds& bounds) {
  DocumentPlane p;
  p.plane.point = bounds.empty() ? Vec3d{} : bounds.center();
  p.plane.normal = {0, 0, 1};
  return p;
}

DocumentMesh document_mesh(const QString& path) {
  DocumentMesh m;
  m.path = std::filesystem::absolute(path.toStdString());
  try {
    m.hash = file_content_hash(m.path);
  } catch (const std::exception&) {
    m.hash.clear();
  }
  return m;
}

}  // namespace

DocumentFiles::DocumentFiles(Session& session, ScanJobs& jobs, QWidget* window)
    : QObject(window), session_(session), jobs_(jobs), window_(window) {
  autosave_timer_.setInterval(kAutosaveMs);
  connect(&autosave_timer_, &QTimer::timeout, this, &DocumentFiles::autosave);
  autosave_timer_.start();
}

void DocumentFiles::error(const QString& title, const QString& text) {
  emit message(text);
  if (qEnvironmentVariableIsSet("SKETCH3D_NO_DIALOGS")) {
    qWarning("%s: %s", qPrintable(title), qPrintable(text));
    return;
  }
  QMessageBox::warning(window_, title, text);
}

void DocumentFiles::new_document(const QStringList& meshes, const QString& path, bool with_plane) {
  jobs_.load(meshes, [this, meshes, path, with_plane](ScanJobResult r) {
    if (r.cancelled) return;
    if (!r.error.isEmpty()) error(tr("Cannot open mesh"), r.error);
    Document doc;
    for (int i = 0; i < static_cast<int>(r.scans.size()); ++i)
      doc.meshes.push_back(document_mesh(meshes[i]));
    std::vector<LoadedScan> scans = std::move(r.scans);
    session_.reset(std::move(doc), std::move(scans), path);
    if (with_plane) {
      std::vector<DocumentPlane> planes{default_plane(session_.bounds())};
      session_.set_planes(planes);
    }
    emit opened();
  });
}

void DocumentFiles::open(const QString& path, const QStringList& extra_meshes,
                         const QString& save_path) {
  Document doc;
  try {
    doc = load_document(path.toStdString());
  } catch (const std::exception& e) {
    error(tr("Cannot open document"), QString::fromStdString(e.what()));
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
  const QString target = save_path.isEmpty() ? path : save_path;
  jobs_.load(meshes, [this, shared, path, target](ScanJobResult r) {
    if (r.cancelled) return;  // the open document stays as it was
    if (!r.error.isEmpty()) {
      error(tr("Cannot open document"), tr("%1: %2").arg(path, r.error));
      return;
    }
    session_.reset(std::move(*shared), std::move(r.scans), target);
    if (!target.isEmpty()) remember(target);
    emit opened();
  });
}

void DocumentFiles::add_mesh(const QString& path) {
  jobs_.load({path}, [this, path](ScanJobResult r) {
    if (r.cancelled) return;
    if (!r.error.isEmpty() || r.scans.empty()) {
      error(tr("Cannot open mesh"), r.error);
      return;
    }
    if (!r.scans[0].warning.empty())
      emit message(QString::fromStdString(r.scans[0].path + ": " + r.scans[0].warning));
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
  QString path = QFileDialog::getSaveFileName(window_, tr("Save sketch"), session_.path(),
                                              tr("sketch3d documents (*.sketch.json)"));
  if (path.isEmpty()) return false;
  if (!path.endsWith(".sketch.json")) path += ".sketch.json";
  try {
    session_.save(path);
  } catch (const std::exception& e) {
    error(tr("Cannot save"), QString::fromStdString(e.what()));
    return false;
  }
  remember(path);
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
  if (qEnvironmentVariableIsSet("SKETCH3D_NO_DIALOGS")) return true;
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

QString DocumentFiles::recovery_path() {
  const QString dir = QStandardPaths::writableLocation(QStandardPaths::AppDataLocation);
  QDir().mkpath(dir);
  return dir + "/recovery.sketch.json";
}

void DocumentFiles::autosave() {
  if (!session_.modified()) return;
  try {
    save_document(session_.document(), recovery_path().toStdString());
    QSettings().setValue("recovery_of", session_.path());
  } catch (const std::exception& e) {
    emit message(tr("Autosave failed: %1").arg(e.what()));
  }
}

void DocumentFiles::remove_recovery() {
  QFile::remove(recovery_path());
  QSettings().remove("recovery_of");
}

bool DocumentFiles::offer_recovery() {
  const QString path = recovery_path();
  if (!QFileInfo::exists(path)) return false;
  if (qEnvironmentVariableIsSet("SKETCH3D_NO_DIALOGS")) return false;
  const QString original = QSettings().value("recovery_of").toString();
  const auto answer =
      QMessageBox::question(window_, tr("Recover sketch"),
                            tr("sketch3d did not close normally. Restore the autosaved sketch%1?")
                                .arg(original.isEmpty() ? QString() : tr(" of %1").arg(original)),
                            QMessageBox::Yes | QMessageBox::No, QMessageBox::Yes);
  if (answer != QMessageBox::Yes) {
    remove_recovery();
    return false;
  }
  open(path, {}, original);
  return true;
}

}  // namespace sketch::gui
