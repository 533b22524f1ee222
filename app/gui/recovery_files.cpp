// SPDX-License-Identifier: GPL-3.0-or-later
#include "recovery_files.h"

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSaveFile>
#include <QSet>
#include <QSettings>
#include <QStandardPaths>
#include <QUuid>

#include <algorithm>

#include "sketch/document/document.h"

namespace sketch::gui {
namespace {

constexpr int kDefaultAutosaveMs = 60'000;
constexpr const char* kLock = ".lock";
constexpr const char* kInfo = ".info.json";
constexpr const char* kAutosave = ".sketch.json";

}  // namespace

QString recovery_folder() {
  const QString dir =
      QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) + "/recovery";
  QDir().mkpath(dir);
  return dir;
}

int autosave_interval_ms() {
  bool ok = false;
  int ms = qEnvironmentVariableIntValue("SKETCH3D_AUTOSAVE_MS", &ok);
  if (ok && ms > 0) return ms;
  ms = QSettings().value("autosave/interval_ms").toInt(&ok);
  return ok && ms > 0 ? ms : kDefaultAutosaveMs;
}

RecoverySlot::RecoverySlot(QString folder, QString id)
    : folder_(std::move(folder)), id_(std::move(id)), lock_(file(kLock)) {
  // A window may live for days: only a dead owner makes a lock stale, never its age.
  lock_.setStaleLockTime(0);
}

RecoverySlot::~RecoverySlot() = default;  // QLockFile unlocks (and removes the lock file)

std::unique_ptr<RecoverySlot> RecoverySlot::create(const QString& folder) {
  std::unique_ptr<RecoverySlot> slot(
      new RecoverySlot(folder, QUuid::createUuid().toString(QUuid::WithoutBraces)));
  if (slot->lock_.tryLock(0)) slot->set_document({});
  return slot;
}

std::unique_ptr<RecoverySlot> RecoverySlot::claim(const QString& folder, const QString& id) {
  std::unique_ptr<RecoverySlot> slot(new RecoverySlot(folder, id));
  if (!slot->lock_.tryLock(0)) return nullptr;
  QFile info(slot->file(kInfo));
  if (info.open(QIODevice::ReadOnly))
    slot->document_ = QJsonDocument::fromJson(info.readAll()).object().value("document").toString();
  return slot;
}

QString RecoverySlot::file(const char* suffix) const {
  return folder_ + "/" + id_ + QLatin1String(suffix);
}

QString RecoverySlot::autosave_path() const {
  return file(kAutosave);
}

bool RecoverySlot::has_autosave() const {
  return QFileInfo::exists(autosave_path());
}

QDateTime RecoverySlot::autosaved() const {
  const QFileInfo f(autosave_path());
  return f.exists() ? f.lastModified() : QDateTime();
}

bool RecoverySlot::set_document(const QString& path) {
  document_ = path.isEmpty() ? QString() : QFileInfo(path).absoluteFilePath();
  QJsonObject o;
  o["document"] = document_;
  o["pid"] = QCoreApplication::applicationPid();
  QSaveFile f(file(kInfo));
  if (!f.open(QIODevice::WriteOnly)) return false;
  f.write(QJsonDocument(o).toJson());
  return f.commit();
}

void RecoverySlot::write(const Document& document) {
  save_document(document, autosave_path().toStdString());
}

void RecoverySlot::clear() {
  QFile::remove(autosave_path());
}

void RecoverySlot::remove() {
  clear();
  QFile::remove(file(kInfo));
  lock_.unlock();
}

std::vector<std::unique_ptr<RecoverySlot>> claim_orphans(const QString& folder) {
  QSet<QString> ids;
  const QStringList names = QDir(folder).entryList(
      {QString("*") + kInfo, QString("*") + kAutosave, QString("*") + kLock}, QDir::Files);
  for (const QString& name : names)
    ids.insert(name.left(name.indexOf('.')));  // ids have no dots
  std::vector<std::unique_ptr<RecoverySlot>> orphans;
  for (const QString& id : ids) {
    std::unique_ptr<RecoverySlot> slot = RecoverySlot::claim(folder, id);
    if (!slot) continue;  // a live window's, or unreadable
    if (slot->has_autosave())
      orphans.push_back(std::move(slot));
    else
      slot->remove();  // it crashed before its first autosave: nothing to offer
  }
  std::sort(orphans.begin(), orphans.end(),
            [](const auto& a, const auto& b) { return a->autosaved() > b->autosaved(); });
  return orphans;
}

QString recovery_description(const RecoverySlot& slot) {
  return slot.document().isEmpty()
             ? QCoreApplication::translate("sketch3d", "an autosaved untitled sketch")
             : QCoreApplication::translate("sketch3d", "the autosaved sketch of %1")
                   .arg(slot.document());
}

}  // namespace sketch::gui
