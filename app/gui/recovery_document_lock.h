// SPDX-License-Identifier: GPL-3.0-or-later
// Is this document open in another sketch3d window? Every window holds a QLockFile for the path
// of its document, AppDataLocation/open/<hash of the path>.lock, while it has that document
// open. A second window (in any instance) that opens the same document cannot take the lock
// and opens it as an untitled copy instead, so that neither window's Save overwrites the
// other's work. Locks of crashed windows are stale and taken over.
#pragma once

#include <QLockFile>
#include <QString>

namespace sketch::gui {

/// One spelling per file: absolute, with the folder's symbolic links resolved.
QString document_key(const QString& path);

class DocumentLock {
 public:
  enum class State {
    held,            ///< this window has the document
    open_elsewhere,  ///< another live window has it
    unavailable,     ///< the lock cannot be written (the folder is read-only, say)
  };

  /// Tries to lock `path` for this window.
  explicit DocumentLock(const QString& path);
  DocumentLock(const DocumentLock&) = delete;
  DocumentLock& operator=(const DocumentLock&) = delete;

  State state() const { return state_; }
  /// document_key() of the path.
  const QString& key() const { return key_; }
  /// With open_elsewhere: the process id of the window that has it (0 when unknown).
  qint64 owner_pid() const { return owner_pid_; }

 private:
  QString key_;
  QLockFile lock_;
  State state_ = State::unavailable;
  qint64 owner_pid_ = 0;
};

}  // namespace sketch::gui
