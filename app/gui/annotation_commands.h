// SPDX-License-Identifier: GPL-3.0-or-later
// Undoable changes to markups, categories and the unit. Each keeps the whole thing before and
// after, so undo and redo give back the document exactly (its JSON byte for byte).
#pragma once

#include <QUndoCommand>

#include <optional>
#include <string>
#include <vector>

#include "session.h"

namespace sketch::gui {

/// Adds, changes or removes one markup. A markup with id 0 is new: it takes the document's
/// next id (given back on undo). Commands of the same `drag` (> 0) merge: one drag of a point
/// is one undo step.
class MarkupCommand : public QUndoCommand {
 public:
  MarkupCommand(Session& session, int id, std::optional<Markup> after, const QString& what,
                int drag = 0);
  void redo() override;
  void undo() override;
  int id() const override { return 3; }
  bool mergeWith(const QUndoCommand* other) override;
  /// The markup's id (the new one for an addition).
  int markup_id() const { return id_; }

 private:
  Session& session_;
  int id_;
  int next_before_, next_after_;
  std::optional<Markup> before_, after_;
  int drag_;
};

/// A curve without samples (imported, computed) before and after: closing it, its region side.
class CurveCommand : public QUndoCommand {
 public:
  CurveCommand(Session& session, SurfaceCurve after, const QString& what);
  void redo() override;
  void undo() override;

 private:
  Session& session_;
  SurfaceCurve before_, after_;
};

/// The label, category, description and tags of one annotation of any kind.
class InfoCommand : public QUndoCommand {
 public:
  InfoCommand(Session& session, AnnotationInfo after, const QString& what);
  void redo() override;
  void undo() override;

 private:
  Session& session_;
  AnnotationInfo before_, after_;
};

/// The category list before and after: adding one, its colour, description, visibility, lock.
class CategoriesCommand : public QUndoCommand {
 public:
  CategoriesCommand(Session& session, std::vector<Category> after, const QString& what);
  void redo() override;
  void undo() override;

 private:
  Session& session_;
  std::vector<Category> before_, after_;
};

/// Renames a category and moves its annotations along (check rename_category's rules first).
class RenameCategoryCommand : public QUndoCommand {
 public:
  RenameCategoryCommand(Session& session, std::string from, std::string to);
  void redo() override;
  void undo() override;

 private:
  Session& session_;
  std::string from_, to_;
};

/// An import: the curves, markups, categories, next id and unit before and after.
class ImportCommand : public QUndoCommand {
 public:
  ImportCommand(Session& session, ImportedParts after, const QString& what);
  void redo() override;
  void undo() override;

 private:
  Session& session_;
  ImportedParts before_, after_;
};

class UnitCommand : public QUndoCommand {
 public:
  UnitCommand(Session& session, std::string unit);
  void redo() override;
  void undo() override;

 private:
  Session& session_;
  std::string before_, after_;
};

}  // namespace sketch::gui
