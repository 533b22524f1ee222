// SPDX-License-Identifier: GPL-3.0-or-later
// The strokes panel: every stroke with its label and length; the selected stroke's colour,
// width and label can be changed (each change undoable).
#pragma once

#include <QDockWidget>

#include <optional>

class QListWidget;
class QLineEdit;
class QDoubleSpinBox;
class QPushButton;

namespace sketch::gui {

class Session;

class StrokesPanel : public QDockWidget {
  Q_OBJECT
 public:
  StrokesPanel(Session& session, QWidget* parent);

  std::optional<std::size_t> selected() const;
  void select(std::optional<std::size_t> index);
  void refresh();

 signals:
  void selection_changed();

 private:
  void edit_label();
  void edit_width(double value);
  void edit_color();
  void delete_selected();

  Session& session_;
  QListWidget* list_;
  QLineEdit* label_;
  QDoubleSpinBox* width_;
  QPushButton* color_;
  QPushButton* delete_;
  bool refreshing_ = false;
};

}  // namespace sketch::gui
