// SPDX-License-Identifier: GPL-3.0-or-later
// The sketch3d main window: the 3D view, the tool modes, menus, panels and status bar, wired to
// the session that holds the document.
#pragma once

#include <QMainWindow>

#include <memory>

#include "scene_actors.h"
#include "sketch_view.h"

class QActionGroup;
class QComboBox;
class QLabel;

namespace sketch::gui {

class Session;
class ScanJobs;
class DocumentFiles;
class StrokeTool;
class PlanePanel;
class PlaneGizmo;
class TabletInput;
class LandmarkTool;
class GeodesicTool;
class KnotTool;
class DistanceView;
class LandmarksPanel;
class AnnotationsPanel;
class ClosedCurves;

class MainWindow : public QMainWindow {
  Q_OBJECT
 public:
  MainWindow();
  ~MainWindow() override;

  Session& session() { return *session_; }
  SketchView& view() { return *view_; }
  DocumentFiles& files() { return *files_; }
  ScanJobs& jobs() { return *jobs_; }
  StrokeTool& stroke_tool() { return *stroke_tool_; }
  PlanePanel& plane_panel() { return *plane_panel_; }
  LandmarkTool& landmark_tool() { return *landmark_tool_; }
  GeodesicTool& geodesic_tool() { return *geodesic_tool_; }
  KnotTool& knot_tool() { return *knot_tool_; }
  DistanceView& distance_view() { return *distance_view_; }
  LandmarksPanel& landmarks_panel() { return *landmarks_panel_; }
  AnnotationsPanel& annotations_panel() { return *annotations_panel_; }
  /// The annotation selected in the Annotations panel, else the stroke selected in the Strokes
  /// panel: its id, or 0.
  int selected_annotation() const;
  /// Edit › Close curve: closes the selected stroke or curve on the surface (undoable); false,
  /// with a message saying why, when it cannot.
  bool close_selected();
  ClosedCurves& closed_curves() { return *closed_curves_; }
  /// Where pen input comes from (the Input menu): Qt tablet events, a raw HID tablet, replays.
  TabletInput& tablet_input() { return *tablet_input_; }

  void set_mode(ToolMode mode);
  void set_stroke_style(StrokeStyle style);
  /// Writes the view as a PNG; false on failure.
  bool save_screenshot(const QString& path);

 protected:
  void closeEvent(QCloseEvent* event) override;
  /// Dropped meshes are added to the scene; a dropped .sketch.json is opened.
  void dragEnterEvent(QDragEnterEvent* event) override;
  void dropEvent(QDropEvent* event) override;

 private:
  void build_menus();
  void build_toolbar();
  void build_status_bar();
  void on_meshes_changed();
  void on_planes_changed();
  void on_strokes_changed();
  void on_picked(double x, double y, ToolMode mode);
  /// The Erase tool on a markup point: a template's point loses its position, any other
  /// markup goes. True when there was one.
  bool erase_point(double x, double y);
  void on_hovered(double x, double y);
  /// Ribbons turn to face the new view direction.
  void on_camera_moved();
  void update_title();

  std::unique_ptr<Session> session_;
  SketchView* view_;
  std::unique_ptr<SceneActors> actors_;
  ScanJobs* jobs_;
  DocumentFiles* files_;
  std::unique_ptr<StrokeTool> stroke_tool_;
  PlanePanel* plane_panel_;
  LandmarkTool* landmark_tool_;
  GeodesicTool* geodesic_tool_;
  KnotTool* knot_tool_;
  DistanceView* distance_view_;
  LandmarksPanel* landmarks_panel_;
  AnnotationsPanel* annotations_panel_;
  ClosedCurves* closed_curves_;
  std::unique_ptr<PlaneGizmo> gizmo_;
  TabletInput* tablet_input_;
  StrokeStyle style_ = StrokeStyle::tube;
  QActionGroup* modes_ = nullptr;
  QComboBox* placement_ = nullptr;
  QLabel* triangles_label_;
  QLabel* stroke_label_;
  QLabel* cursor_label_;
  QLabel* prompt_label_;
  bool first_frame_ = true;
};

}  // namespace sketch::gui
