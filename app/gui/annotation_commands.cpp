// SPDX-License-Identifier: GPL-3.0-or-later
#include "annotation_commands.h"

namespace sketch::gui {

MarkupCommand::MarkupCommand(Session& session, int id, std::optional<Markup> after,
                             const QString& what, int drag)
    : session_(session),
      id_(id),
      next_before_(session.document().next_id),
      next_after_(session.document().next_id),
      after_(std::move(after)),
      drag_(drag) {
  if (const auto i = session.markup_index(id)) before_ = session.document().markups[*i];
  if (after_ && after_->info.id == 0) {
    id_ = next_before_;
    after_->info.id = id_;
    next_after_ = id_ + 1;
  }
  setText(what);
}

void MarkupCommand::redo() {
  session_.set_next_id(next_after_);
  session_.put_markup(id_, after_);
}

void MarkupCommand::undo() {
  session_.set_next_id(next_before_);
  session_.put_markup(id_, before_);
}

bool MarkupCommand::mergeWith(const QUndoCommand* other) {
  const auto* o = static_cast<const MarkupCommand*>(other);
  if (drag_ == 0 || o->drag_ != drag_ || o->id_ != id_) return false;
  after_ = o->after_;
  return true;
}

CurveCommand::CurveCommand(Session& session, SurfaceCurve after, const QString& what)
    : session_(session), after_(std::move(after)) {
  for (const SurfaceCurve& c : session.document().curves)
    if (c.info.id == after_.info.id) before_ = c;
  setText(what);
}

void CurveCommand::redo() {
  session_.replace_curve(after_.info.id, after_);
}
void CurveCommand::undo() {
  session_.replace_curve(before_.info.id, before_);
}

InfoCommand::InfoCommand(Session& session, AnnotationInfo after, const QString& what)
    : session_(session), after_(std::move(after)) {
  if (const AnnotationInfo* info = session.document().annotation(after_.id)) before_ = *info;
  setText(what);
}

void InfoCommand::redo() {
  session_.set_info(after_.id, after_);
}
void InfoCommand::undo() {
  session_.set_info(before_.id, before_);
}

CategoriesCommand::CategoriesCommand(Session& session, std::vector<Category> after,
                                     const QString& what)
    : session_(session), before_(session.document().categories), after_(std::move(after)) {
  setText(what);
}

void CategoriesCommand::redo() {
  session_.set_categories(after_);
}
void CategoriesCommand::undo() {
  session_.set_categories(before_);
}

RenameCategoryCommand::RenameCategoryCommand(Session& session, std::string from, std::string to)
    : session_(session), from_(std::move(from)), to_(std::move(to)) {
  setText(QObject::tr("Rename category \"%1\"").arg(QString::fromStdString(from_)));
}

void RenameCategoryCommand::redo() {
  session_.rename_category(from_, to_);
}
void RenameCategoryCommand::undo() {
  session_.rename_category(to_, from_);
}

ImportCommand::ImportCommand(Session& session, ImportedParts after, const QString& what)
    : session_(session), before_(session.imported_parts()), after_(std::move(after)) {
  setText(what);
}

void ImportCommand::redo() {
  session_.set_imported_parts(after_);
}
void ImportCommand::undo() {
  session_.set_imported_parts(before_);
}

UnitCommand::UnitCommand(Session& session, std::string unit)
    : session_(session), before_(session.document().unit), after_(std::move(unit)) {
  setText(QObject::tr("Set unit to %1").arg(QString::fromStdString(after_)));
}

void UnitCommand::redo() {
  session_.set_unit(after_);
}
void UnitCommand::undo() {
  session_.set_unit(before_);
}

}  // namespace sketch::gui
