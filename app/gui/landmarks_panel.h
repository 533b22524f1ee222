// SPDX-License-Identifier: GPL-3.0-or-later
// The landmarks panel: the active template's landmarks in order, each placed, skipped or still
// to place, with the next one marked and named ("3 of 12: nasion"); Load template…, Skip, Place
// again, Up and Down (each undoable through the Landmark tool), and Stop, after which clicks
// add landmarks of their own.
#pragma once

#include <QDockWidget>

class QLabel;
class QListWidget;
class QPushButton;

namespace sketch::gui {

class LandmarkTool;

class LandmarksPanel : public QDockWidget {
  Q_OBJECT
 public:
  LandmarksPanel(LandmarkTool& tool, QWidget* parent);

  QListWidget* list() const { return list_; }
  QLabel* prompt() const { return prompt_; }
  void refresh();
  /// Load template…: asks for a file (without dialogs, SKETCH3D_NO_DIALOGS, reads
  /// SKETCH3D_TEMPLATE).
  void load_dialog();

 private:
  LandmarkTool& tool_;
  QLabel* prompt_;
  QListWidget* list_;
  QPushButton *skip_, *again_, *up_, *down_, *stop_;
};

}  // namespace sketch::gui
