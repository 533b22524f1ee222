// SPDX-License-Identifier: GPL-3.0-or-later
#include "recovery_document_lock.h"

#include <QCryptographicHash>
#include <QDir>
#include <QFileInfo>
#include <QStandardPaths>

namespace sketch::gui {
namespace {

QString lock_path(const QString& key) {
  const QString dir = QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) + "/open";
  QDir().mkpath(dir);
  const QByteArray hash = QCryptographicHash::hash(key.toUtf8(), QCryptographicHash::Sha1);
  return dir + "/" + QString::fromLatin1(hash.toHex().left(24)) + ".lock";
}

}  // namespace

QString document_key(const QString& path) {
  const QFileInfo file(path);
  const QString folder = QFileInfo(file.absolutePath()).canonicalFilePath();
  return QDir::cleanPath((folder.isEmpty() ? file.absolutePath() : folder) + "/" + file.fileName());
}

DocumentLock::DocumentLock(const QString& path) : key_(document_key(path)), lock_(lock_path(key_)) {
  lock_.setStaleLockTime(0);  // only a dead owner makes it stale
  if (lock_.tryLock(0)) {
    state_ = State::held;
  } else if (lock_.error() == QLockFile::LockFailedError) {
    state_ = State::open_elsewhere;
    QString host, app;
    if (!lock_.getLockInfo(&owner_pid_, &host, &app)) owner_pid_ = 0;
  }
}

}  // namespace sketch::gui
