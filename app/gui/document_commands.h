// SPDX-License-Identifier: GPL-3.0-or-later
// Undoable changes to the document. Each command says in its text what it will undo
// ("Undo Add stroke 3", "Undo Move plane").
#pragma once

#include <QUndoCommand>

#include "session.h"

namespace sketch::gui {

class AddStrokeCommand : public QUndoCommand {
 public:
  AddStrokeCommand(Session& session, DrawnStroke stroke);
  void redo() override;
  void undo() override;

 private:
  Session& session_;
  DrawnStroke stroke_;
  std::size_t index_;
};

class DeleteStrokeCommand : public QUndoCommand {
 public:
  DeleteStrokeCommand(Session& session, std::size_t index);
  void redo() override;
  void undo() override;

 private:
  Session& session_;
  std::size_t index_;
  DrawnStroke stroke_;
};

/// Colour, width, label or a refit: the whole stroke before and after.
class EditStrokeCommand : public QUndoCommand {
 public:
  /// `drag`: edits of one drag merge, and only those (0: consecutive edits of the same
  /// property merge, as a slider's).
  EditStrokeCommand(Session& session, std::size_t index, DrawnStroke after, const QString& what,
                    int drag = 0);
  void redo() override;
  void undo() override;
  int id() const override { return 1; }
  /// Consecutive edits of the same property of the same stroke (dragging a slider) merge.
  bool mergeWith(const QUndoCommand* other) override;

 private:
  Session& session_;
  std::size_t index_;
  DrawnStroke before_, after_;
  int drag_;
};

/// Adding, removing, moving or rotating drawing planes: the plane list before and after.
class SetPlanesCommand : public QUndoCommand {
 public:
  SetPlanesCommand(Session& session, std::vector<DocumentPlane> after, const QString& what);
  void redo() override;
  void undo() override;
  int id() const override { return 2; }
  bool mergeWith(const QUndoCommand* other) override;

 private:
  Session& session_;
  std::vector<DocumentPlane> before_, after_;
};

class AddMeshCommand : public QUndoCommand {
 public:
  AddMeshCommand(Session& session, LoadedScan scan, DocumentMesh mesh);
  void redo() override;
  void undo() override;

 private:
  Session& session_;
  LoadedScan scan_;
  DocumentMesh mesh_;
};

}  // namespace sketch::gui
