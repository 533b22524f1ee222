// SPDX-License-Identifier: GPL-3.0-or-later
// Crash recovery files: one autosave per open document, in AppDataLocation/recovery/. Every
// window holds a slot there, named by an id that stays the same for the window's life:
//   <id>.lock          a QLockFile, held while the window lives
//   <id>.info.json     the document the slot belongs to: {"document": "/abs/x.sketch.json"}
//                      ("" for an untitled sketch)
//   <id>.sketch.json   the last autosave, once there is one
// A slot whose lock has no live owner (the process crashed or was killed: QLockFile notices
// that the process that wrote the lock is gone) is orphaned. Its autosave is what gets offered
// back at the next start. A live window's slot is never orphaned, so two instances never see
// each other's autosaves as left over from a crash.
#pragma once

#include <QDateTime>
#include <QLockFile>
#include <QString>

#include <memory>
#include <vector>

namespace sketch {
struct Document;
}

namespace sketch::gui {

/// AppDataLocation/recovery, created when missing.
QString recovery_folder();

/// How often a modified document is autosaved: SKETCH3D_AUTOSAVE_MS when set, else the setting
/// "autosave/interval_ms", else one minute (values below 1 ms count as unset).
int autosave_interval_ms();

class RecoverySlot {
 public:
  /// A new slot with a fresh id in `folder`, locked (see locked()).
  static std::unique_ptr<RecoverySlot> create(const QString& folder);
  /// Slot `id` in `folder`, locked for us, if no live process holds it; else nullptr.
  static std::unique_ptr<RecoverySlot> claim(const QString& folder, const QString& id);

  /// Unlocks. The other files stay: call remove() first when they are not wanted.
  ~RecoverySlot();
  RecoverySlot(const RecoverySlot&) = delete;
  RecoverySlot& operator=(const RecoverySlot&) = delete;

  const QString& id() const { return id_; }
  bool locked() const { return lock_.isLocked(); }
  QString autosave_path() const;
  bool has_autosave() const;
  /// When the autosave was written (invalid without one).
  QDateTime autosaved() const;

  /// The document this slot belongs to (an absolute path), empty for an untitled sketch.
  const QString& document() const { return document_; }
  /// Records the document in the sidecar; false when it cannot be written.
  bool set_document(const QString& path);

  /// Writes the autosave atomically; throws sketch::DocumentError naming the file.
  void write(const Document& document);
  /// Removes the autosave only (the document was saved, or its changes given up).
  void clear();
  /// Removes every file of the slot, the lock last.
  void remove();

 private:
  RecoverySlot(QString folder, QString id);
  QString file(const char* suffix) const;

  QString folder_;
  QString id_;
  QString document_;
  QLockFile lock_;
};

/// The orphaned slots in `folder` that hold an autosave, newest first, claimed by this process
/// (another instance starting now does not offer them too). Orphaned slots without an autosave
/// are removed.
std::vector<std::unique_ptr<RecoverySlot>> claim_orphans(const QString& folder);

/// "the autosaved sketch of /path/x.sketch.json" or "an autosaved untitled sketch".
QString recovery_description(const RecoverySlot& slot);

}  // namespace sketch::gui
