// SPDX-License-Identifier: GPL-3.0-or-later
// The annotations panel: every annotation (strokes, curves, landmarks, lines, angles) in a tree
// by category, with a filter; each category shown or hidden and locked or not by the boxes on
// its row; categories added, renamed, recoloured and described; the selected annotation's
// label, category, description and tags edited, and a stroke's width and colour. The selected
// row is the app's selection. Every change is undoable.
#pragma once

#include <QDockWidget>

#include <cstddef>
#include <optional>
#include <string>

#include "sketch/annotations/annotation.h"

class QComboBox;
class QLineEdit;
class QPushButton;
class QTreeWidget;
class QTreeWidgetItem;

namespace sketch::gui {

class Session;
class StrokeStyleFields;

class AnnotationsPanel : public QDockWidget {
  Q_OBJECT
 public:
  AnnotationsPanel(Session& session, QWidget* parent);

  /// Columns of the tree: the name, then the boxes of a category row.
  enum Column { name_column, shown_column, locked_column };

  QTreeWidget* tree() const { return tree_; }
  QLineEdit* filter() const { return filter_; }
  void refresh();

  /// The selected annotation's id, or 0 (a category row, or nothing, is selected).
  int selected_id() const;
  void select_id(int id);
  /// The selected annotation as an index into the document's strokes, when it is a stroke.
  std::optional<std::size_t> selected_stroke() const;
  /// Selects stroke `index` (nothing: no selection at all).
  void select_stroke(std::optional<std::size_t> index);
  StrokeStyleFields* stroke_style() const { return style_; }
  /// The category whose row (or one of whose annotations) is selected; "" for none.
  std::string selected_category() const;

  // What the buttons and fields do; false with a message when the change is not allowed.
  bool add_category(const std::string& name);
  bool rename_category(const std::string& from, const std::string& to);
  bool set_category_shown(const std::string& name, bool shown);
  bool set_category_locked(const std::string& name, bool locked);
  /// Moves annotation `id` into `category` ("" for none).
  bool set_annotation_category(int id, const std::string& category);
  bool set_annotation_text(int id, const std::string& label, const std::string& description,
                           const std::string& tags);
  /// Export region…: the selected closed annotation's region alone, to a file asked for
  /// (without dialogs, SKETCH3D_NO_DIALOGS: SKETCH3D_REGION_OUT).
  void export_region_dialog();

 signals:
  void message(const QString& text);
  /// The user, or select_id / select_stroke, chose another row.
  void selection_changed();

 private:
  void on_item_changed(QTreeWidgetItem* item, int column);
  void show_selection();
  void apply_fields();
  bool locked_id(int id) const;
  /// Sets a category's visible or locked flag as one undo step named `what` ("%1": its name).
  bool set_category_flag(const std::string& name, bool Category::*flag, bool value,
                         const QString& what);

  Session& session_;
  QLineEdit* filter_;
  QTreeWidget* tree_;
  QLineEdit *label_, *description_, *tags_;
  QComboBox* category_;
  QPushButton *add_, *rename_, *colour_, *export_region_;
  StrokeStyleFields* style_;
  bool refreshing_ = false;
  bool in_item_change_ = false;  ///< inside on_item_changed, called from the item's setData
  bool refresh_queued_ = false;
};

}  // namespace sketch::gui
