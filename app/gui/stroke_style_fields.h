// SPDX-License-Identifier: GPL-3.0-or-later
// The drawn look of the selected stroke, in the Annotations panel: its width and its colour,
// each change one undo step. Disabled when no stroke is selected or its category is locked.
#pragma once

#include <QWidget>

#include <cstddef>
#include <optional>

class QDoubleSpinBox;
class QPushButton;

namespace sketch::gui {

class Session;

class StrokeStyleFields : public QWidget {
  Q_OBJECT
 public:
  StrokeStyleFields(Session& session, QWidget* parent = nullptr);

  /// Shows stroke `index` of the document (nothing: cleared and disabled).
  void show_stroke(std::optional<std::size_t> index, bool locked);
  QDoubleSpinBox* width() const { return width_; }
  QPushButton* colour() const { return colour_; }

 private:
  void edit_width(double value);
  void edit_colour();

  Session& session_;
  QDoubleSpinBox* width_;
  QPushButton* colour_;
  std::optional<std::size_t> stroke_;
  bool showing_ = false;
};

}  // namespace sketch::gui
