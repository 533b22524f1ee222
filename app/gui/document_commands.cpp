// SPDX-License-Identifier: GPL-3.0-or-later
#include "document_commands.h"

#include <QFileInfo>

namespace sketch::gui {

AddStrokeCommand::AddStrokeCommand(Session& session, DrawnStroke stroke)
    : session_(session), stroke_(std::move(stroke)), index_(session.document().strokes.size()) {
  // A new stroke takes the next id; undo gives it back, redo takes it again.
  stroke_.info.id = session.document().next_id;
  setText(QObject::tr("Add stroke %1").arg(index_ + 1));
}

void AddStrokeCommand::redo() {
  session_.insert_stroke(index_, stroke_);
  session_.set_next_id(stroke_.info.id + 1);
}
void AddStrokeCommand::undo() {
  session_.remove_stroke(index_);
  session_.set_next_id(stroke_.info.id);
}

DeleteStrokeCommand::DeleteStrokeCommand(Session& session, std::size_t index)
    : session_(session), index_(index), stroke_(session.document().strokes[index]) {
  const QString label = QString::fromStdString(stroke_.info.label);
  setText(label.isEmpty() ? QObject::tr("Delete stroke %1").arg(index + 1)
                          : QObject::tr("Delete stroke \"%1\"").arg(label));
}

void DeleteStrokeCommand::redo() {
  session_.remove_stroke(index_);
}
void DeleteStrokeCommand::undo() {
  session_.insert_stroke(index_, stroke_);
}

EditStrokeCommand::EditStrokeCommand(Session& session, std::size_t index, DrawnStroke after,
                                     const QString& what, int drag)
    : session_(session),
      index_(index),
      before_(session.document().strokes[index]),
      after_(std::move(after)),
      drag_(drag) {
  setText(QObject::tr("%1 of stroke %2").arg(what).arg(index + 1));
}

void EditStrokeCommand::redo() {
  session_.replace_stroke(index_, after_);
}
void EditStrokeCommand::undo() {
  session_.replace_stroke(index_, before_);
}

bool EditStrokeCommand::mergeWith(const QUndoCommand* other) {
  const auto* o = static_cast<const EditStrokeCommand*>(other);
  if (o->index_ != index_ || o->text() != text() || o->drag_ != drag_) return false;
  after_ = o->after_;
  return true;
}

SetPlanesCommand::SetPlanesCommand(Session& session, std::vector<DocumentPlane> after,
                                   const QString& what)
    : session_(session), before_(session.document().planes), after_(std::move(after)) {
  setText(what);
}

void SetPlanesCommand::redo() {
  session_.set_planes(after_);
}
void SetPlanesCommand::undo() {
  session_.set_planes(before_);
}

bool SetPlanesCommand::mergeWith(const QUndoCommand* other) {
  const auto* o = static_cast<const SetPlanesCommand*>(other);
  if (o->text() != text() || o->after_.size() != after_.size()) return false;
  after_ = o->after_;
  return true;
}

AddMeshCommand::AddMeshCommand(Session& session, LoadedScan scan, DocumentMesh mesh)
    : session_(session), scan_(std::move(scan)), mesh_(std::move(mesh)) {
  setText(QObject::tr("Add mesh %1").arg(QFileInfo(QString::fromStdString(scan_.path)).fileName()));
}

void AddMeshCommand::redo() {
  session_.add_scan(scan_, mesh_);
}
void AddMeshCommand::undo() {
  session_.remove_last_scan();
}

}  // namespace sketch::gui
