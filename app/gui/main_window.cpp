// SPDX-License-Identifier: GPL-3.0-or-later
#include "main_window.h"

#include <vtkPolyData.h>
#include <vtkRenderer.h>
#include <QActionGroup>
#include <QApplication>
#include <QCloseEvent>
#include <QColorDialog>
#include <QComboBox>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QLabel>
#include <QMenuBar>
#include <QMimeData>
#include <QStatusBar>
#include <QToolBar>
#include <QTreeWidget>

#include "annotation_commands.h"
#include "annotation_import.h"
#include "annotations_panel.h"
#include "closed_curves.h"
#include "derived_curves.h"
#include "distance_view.h"
#include "document_commands.h"
#include "document_files.h"
#include "geodesic_tool.h"
#include "knot_tool.h"
#include "landmark_tool.h"
#include "landmarks_panel.h"
#include "markup_actors.h"
#include "measurements_panel.h"
#include "plane_gizmo.h"
#include "plane_panel.h"
#include "pressure_curve_dialog.h"
#include "region_actors.h"
#include "scan_jobs.h"
#include "session.h"
#include "sketch/annotations/markup_pointer.h"
#include "sketch/strokes/curve.h"
#include "stroke_tool.h"
#include "tablet_input.h"
#include "tablet_input_menu.h"

namespace sketch::gui {

MainWindow::MainWindow()
    : session_(std::make_unique<Session>()),
      view_(new SketchView(this)),
      triangles_label_(new QLabel),
      stroke_label_(new QLabel),
      cursor_label_(new QLabel),
      prompt_label_(new QLabel) {
  setCentralWidget(view_);
  actors_ = std::make_unique<SceneActors>(view_->renderer());
  jobs_ = new ScanJobs(statusBar());
  files_ = new DocumentFiles(*session_, *jobs_, this);
  stroke_tool_ = std::make_unique<StrokeTool>(*session_, *actors_, *view_);
  plane_panel_ = new PlanePanel(
      *session_, [this] { return view_->camera(); },
      [this] { return annotations_panel_->selected_stroke(); }, this);
  landmark_tool_ = new LandmarkTool(*session_, *view_, this);
  geodesic_tool_ = new GeodesicTool(*session_, *view_, this);
  knot_tool_ = new KnotTool(
      *session_, *view_, [this] { return annotations_panel_->selected_stroke(); }, this);
  distance_view_ = new DistanceView(*session_, *view_, this);
  connect(distance_view_, &DistanceView::message, this,
          [this](const QString& m) { statusBar()->showMessage(m, 10000); });
  connect(session_.get(), &Session::meshes_changed, distance_view_, &DistanceView::hide);
  landmarks_panel_ = new LandmarksPanel(*landmark_tool_, this);
  annotations_panel_ = new AnnotationsPanel(*session_, this);
  closed_curves_ = new ClosedCurves(*session_, this);
  connect(closed_curves_, &ClosedCurves::message, this,
          [this](const QString& m) { statusBar()->showMessage(m, 6000); });
  addDockWidget(Qt::RightDockWidgetArea, annotations_panel_);
  addDockWidget(Qt::RightDockWidgetArea, plane_panel_);
  tabifyDockWidget(plane_panel_, landmarks_panel_);
  plane_panel_->raise();
  landmarks_panel_->setMaximumWidth(340);
  annotations_panel_->setMaximumWidth(340);
  auto* measurements = new MeasurementsPanel(*session_, this);
  addDockWidget(Qt::BottomDockWidgetArea, measurements);
  measurements->hide();  // View › Measurements; the view keeps its size until then
  // The view is what matters: panels stay narrow.
  plane_panel_->setMaximumWidth(340);
  gizmo_ = std::make_unique<PlaneGizmo>(
      view_->interactor(), [this](const DrawingPlane& plane, bool finished) {
        if (!finished) return;
        std::vector<DocumentPlane> planes = session_->document().planes;
        if (planes.empty()) return;
        planes[session_->active_plane].plane = plane;
        session_->undo_stack()->push(new SetPlanesCommand(*session_, planes, tr("Move plane")));
      });

  build_menus();
  tablet_input_ = new TabletInput(*view_, this);
  add_input_menu(*this, *tablet_input_);
  build_toolbar();
  build_status_bar();
  // One window: shortcuts work wherever the focus is (line edits still take their own keys).
  for (QAction* a : findChildren<QAction*>())
    a->setShortcutContext(Qt::ApplicationShortcut);

  connect(view_, &SketchView::stroke_started, this,
          [this](const PenSample& s, const Camera& c) { stroke_tool_->begin(s, c); });
  connect(view_, &SketchView::stroke_sample, this,
          [this](const PenSample& s) { stroke_tool_->add(s); });
  connect(view_, &SketchView::stroke_finished, this, [this] { stroke_tool_->finish(); });
  connect(view_, &SketchView::picked, this, &MainWindow::on_picked);
  connect(view_, &SketchView::point_pressed, this, [this](double x, double y) {
    if (view_->mode() == ToolMode::geodesic)
      geodesic_tool_->press(x, y);
    else if (view_->mode() == ToolMode::edit)
      knot_tool_->press(x, y);
    else
      landmark_tool_->press(x, y);
  });
  connect(view_, &SketchView::point_moved, this, [this](double x, double y) {
    if (view_->mode() == ToolMode::geodesic)
      geodesic_tool_->move(x, y);
    else if (view_->mode() == ToolMode::edit)
      knot_tool_->move(x, y);
    else
      landmark_tool_->move(x, y);
  });
  connect(view_, &SketchView::point_released, this, [this] {
    geodesic_tool_->release();
    landmark_tool_->release();
    knot_tool_->release();
  });
  connect(knot_tool_, &KnotTool::stroke_picked, this,
          [this](std::optional<std::size_t> i) { annotations_panel_->select_stroke(i); });
  connect(knot_tool_, &KnotTool::message, this,
          [this](const QString& m) { statusBar()->showMessage(m, 6000); });
  connect(geodesic_tool_, &GeodesicTool::message, this,
          [this](const QString& m) { statusBar()->showMessage(m, 6000); });
  connect(annotations_panel_, &AnnotationsPanel::message, this,
          [this](const QString& m) { statusBar()->showMessage(m, 6000); });
  connect(landmark_tool_, &LandmarkTool::message, this,
          [this](const QString& m) { statusBar()->showMessage(m, 6000); });
  connect(landmark_tool_, &LandmarkTool::template_changed, this,
          [this] { prompt_label_->setText(landmark_tool_->prompt()); });
  connect(view_, &SketchView::hovered, this, &MainWindow::on_hovered);
  connect(view_, &SketchView::camera_moved, this, &MainWindow::on_camera_moved);
  connect(stroke_tool_.get(), &StrokeTool::stroke_added, this, [this](std::size_t i) {
    const LatencyStats l = stroke_tool_->last_latency();
    stroke_label_->setText(tr("last stroke: %1 ms project + fit, per sample p50 %2 ms, p95 %3 ms")
                               .arg(stroke_tool_->last_stroke_ms(), 0, 'f', 2)
                               .arg(l.p50_ms, 0, 'f', 2)
                               .arg(l.p95_ms, 0, 'f', 2));
    annotations_panel_->select_stroke(i);
  });
  connect(stroke_tool_.get(), &StrokeTool::stroke_missed, this,
          [this] { statusBar()->showMessage(tr("The stroke missed every surface"), 4000); });
  connect(session_.get(), &Session::meshes_changed, this, &MainWindow::on_meshes_changed);
  connect(session_.get(), &Session::planes_changed, this, &MainWindow::on_planes_changed);
  connect(session_.get(), &Session::strokes_changed, this, &MainWindow::on_strokes_changed);
  connect(annotations_panel_, &AnnotationsPanel::selection_changed, this, [this] {
    on_strokes_changed();
    knot_tool_->show(view_->mode() == ToolMode::edit);
  });
  connect(session_->undo_stack(), &QUndoStack::cleanChanged, this, &MainWindow::update_title);
  connect(files_, &DocumentFiles::opened, this, [this] {
    view_->camera_controller().reset(session_->bounds());
    update_title();
    view_->render();
  });
  connect(files_, &DocumentFiles::message, this,
          [this](const QString& m) { statusBar()->showMessage(m, 6000); });
  connect(plane_panel_, &PlanePanel::message, this,
          [this](const QString& m) { statusBar()->showMessage(m, 6000); });
  connect(measurements, &MeasurementsPanel::message, this,
          [this](const QString& m) { statusBar()->showMessage(m, 6000); });
  connect(new RegionActors(*session_, *view_, this), &RegionActors::message, this,
          [this](const QString& m) { statusBar()->showMessage(m, 6000); });
  new MarkupActors(*session_, *view_, this);
  tablet_input_->restore_settings();
  QString curve_error;
  view_->set_pressure_curve(saved_pressure_curve(&curve_error));
  if (!curve_error.isEmpty())
    statusBar()->showMessage(tr("%1; using a linear curve").arg(curve_error), 6000);
  update_title();
  setAcceptDrops(true);
  resize(1280, 800);
}

MainWindow::~MainWindow() = default;

void MainWindow::build_menus() {
  QMenu* file = menuBar()->addMenu(tr("&File"));
  file->addAction(
      tr("&New"), this,
      [this] {
        if (files_->may_close()) files_->new_document({}, {}, true);
      },
      QKeySequence::New);
  file->addAction(tr("&Open…"), files_, &DocumentFiles::open_dialog, QKeySequence::Open);
  file->addAction(tr("Open &mesh…"), files_, &DocumentFiles::open_mesh_dialog,
                  QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_O));
  QMenu* recent = file->addMenu(tr("Open &recent"));
  connect(recent, &QMenu::aboutToShow, this, [this, recent] { files_->fill_recent_menu(recent); });
  files_->fill_recent_menu(recent);
  file->addSeparator();
  file->addAction(tr("&Save"), files_, &DocumentFiles::save, QKeySequence::Save);
  file->addAction(tr("Save &as…"), files_, &DocumentFiles::save_as, QKeySequence::SaveAs);
  auto* importer = new AnnotationImport(*session_, this);
  connect(importer, &AnnotationImport::message, this,
          [this](const QString& m) { statusBar()->showMessage(m, 8000); });
  file->addAction(tr("&Import annotations…"), importer, &AnnotationImport::import_dialog,
                  QKeySequence(tr("Ctrl+I")));
  file->addAction(tr("&Export curves…"), files_, &DocumentFiles::export_curves,
                  QKeySequence(tr("Ctrl+E")));
  file->addAction(tr("Save screens&hot…"), this, [this] {
    const QString path = QFileDialog::getSaveFileName(this, tr("Save screenshot"), "sketch3d.png",
                                                      tr("PNG images (*.png)"));
    if (!path.isEmpty() && !save_screenshot(path))
      statusBar()->showMessage(tr("Cannot write %1").arg(path), 6000);
  });
  file->addSeparator();
  file->addAction(tr("&Quit"), this, &QWidget::close, QKeySequence::Quit);

  QMenu* edit = menuBar()->addMenu(tr("&Edit"));
  QAction* undo = session_->undo_stack()->createUndoAction(this, tr("&Undo"));
  undo->setShortcut(QKeySequence::Undo);
  QAction* redo = session_->undo_stack()->createRedoAction(this, tr("&Redo"));
  redo->setShortcut(QKeySequence::Redo);
  edit->addAction(undo);
  edit->addAction(redo);
  edit->addAction(
      tr("&Delete stroke"), this,
      [this] {
        if (const auto sel = annotations_panel_->selected_stroke())
          session_->undo_stack()->push(new DeleteStrokeCommand(*session_, *sel));
      },
      QKeySequence::Delete);
  edit->addAction(
      tr("C&lose curve"), this, [this] { close_selected(); }, QKeySequence(Qt::Key_C));
  edit->addAction(
      tr("S&traighten curve"), this,
      [this] {
        statusBar()->showMessage(straighten_annotation(*session_, selected_annotation()), 8000);
      },
      QKeySequence(Qt::Key_T));
  edit->addAction(tr("&Project onto surface"), this, [this] {
    statusBar()->showMessage(project_annotation(*session_, selected_annotation()), 8000);
  });
  QAction* finish = edit->addAction(
      tr("&Finish geodesic path"), this, [this] { geodesic_tool_->finish(); },
      QKeySequence(Qt::Key_Return));
  QAction* take_back = edit->addAction(
      tr("Take back the last geodesic point"), this, [this] { geodesic_tool_->remove_last(); },
      QKeySequence(Qt::Key_Backspace));
  // Only while a path is being made: Return and Backspace stay the line edits' otherwise.
  finish->setEnabled(false);
  take_back->setEnabled(false);
  connect(geodesic_tool_, &GeodesicTool::path_changed, this, [this, finish, take_back] {
    finish->setEnabled(geodesic_tool_->stop_count() >= 2);
    take_back->setEnabled(geodesic_tool_->stop_count() >= 1);
  });
  edit->addAction(
      tr("Region &side from a click"), this,
      [this] {
        if (closed_curves_->choose_side(selected_annotation())) set_mode(ToolMode::select);
      },
      QKeySequence(Qt::Key_R));
  QMenu* unit = edit->addMenu(tr("Length &unit"));
  auto* units = new QActionGroup(this);
  const std::pair<QString, const char*> unit_names[] = {
      {tr("millimetres (mm)"), "mm"}, {tr("micrometres (um)"), "um"},
      {tr("centimetres (cm)"), "cm"}, {tr("metres (m)"), "m"},
      {tr("inches (in)"), "in"},      {tr("no unit"), ""}};
  for (const auto& [label, code] : unit_names) {
    QAction* a = unit->addAction(label);
    a->setCheckable(true);
    a->setData(QString(code));
    units->addAction(a);
    connect(a, &QAction::triggered, this, [this, c = std::string(code)] {
      if (session_->document().unit != c)
        session_->undo_stack()->push(new UnitCommand(*session_, c));
    });
  }
  connect(unit, &QMenu::aboutToShow, this, [this, units] {
    for (QAction* a : units->actions())
      a->setChecked(a->data().toString().toStdString() == session_->document().unit);
  });
  edit->addAction(tr("Pressure &curve…"), this, [this] {
    PressureCurveDialog dialog(view_->pressure_curve(), this);
    if (dialog.exec() != QDialog::Accepted) return;
    view_->set_pressure_curve(dialog.curve());
    save_pressure_curve(dialog.curve());
  });

  QMenu* view = menuBar()->addMenu(tr("&View"));
  view->addAction(
      tr("&Reset view"), this,
      [this] {
        view_->camera_controller().reset(session_->bounds());
        view_->render();
      },
      QKeySequence(Qt::Key_Home));
  view->addAction(tr("&Distance from selection"), this,
                  [this] { distance_view_->show_from(selected_annotation()); });
  view->addAction(tr("&Hide distance"), this, [this] { distance_view_->hide(); });
  const std::pair<QString, ViewPreset> presets[] = {{tr("&Front"), ViewPreset::front},
                                                    {tr("&Side"), ViewPreset::right},
                                                    {tr("&Top"), ViewPreset::top},
                                                    {tr("&Back"), ViewPreset::back}};
  int key = Qt::Key_1;
  for (const auto& [name, preset] : presets) {
    view->addAction(
        name, this,
        [this, p = preset] {
          view_->camera_controller().preset(p, session_->bounds());
          on_camera_moved();
          view_->render();
        },
        QKeySequence(key++));
  }
  QAction* ribbon = view->addAction(tr("Strokes as &ribbons"));
  ribbon->setCheckable(true);
  connect(ribbon, &QAction::toggled, this,
          [this](bool on) { set_stroke_style(on ? StrokeStyle::ribbon : StrokeStyle::tube); });
  view->addAction(plane_panel_->toggleViewAction());
  view->addAction(landmarks_panel_->toggleViewAction());
  view->addAction(annotations_panel_->toggleViewAction());
  view->addAction(findChild<MeasurementsPanel*>()->toggleViewAction());
}

void MainWindow::build_toolbar() {
  QToolBar* bar = addToolBar(tr("Tools"));
  bar->setObjectName("tools");
  modes_ = new QActionGroup(this);
  const std::pair<QString, ToolMode> modes[] = {
      {tr("Draw"), ToolMode::draw},         {tr("Plane"), ToolMode::plane},
      {tr("Select"), ToolMode::select},     {tr("Erase"), ToolMode::erase},
      {tr("Landmark"), ToolMode::landmark}, {tr("Line"), ToolMode::line},
      {tr("Angle"), ToolMode::angle},       {tr("Geodesic"), ToolMode::geodesic},
      {tr("Edit"), ToolMode::edit}};
  const char* keys[] = {"D", "P", "S", "E", "L", "M", "A", "G", "K"};
  int k = 0;
  for (const auto& [name, mode] : modes) {
    QAction* a = bar->addAction(name, this, [this, m = mode] { set_mode(m); });
    a->setCheckable(true);
    a->setChecked(mode == ToolMode::draw);
    a->setShortcut(QKeySequence(keys[k++]));
    a->setData(static_cast<int>(mode));
    modes_->addAction(a);
  }
  bar->addSeparator();
  placement_ = new QComboBox;
  placement_->addItem(tr("Onto meshes"), static_cast<int>(Placement::meshes));
  placement_->addItem(tr("Onto plane"), static_cast<int>(Placement::plane));
  placement_->addItem(tr("Meshes, else plane"), static_cast<int>(Placement::meshes_then_plane));
  placement_->addItem(tr("Depth of first hit"), static_cast<int>(Placement::first_hit_depth));
  placement_->setCurrentIndex(2);
  session_->settings.placement = Placement::meshes_then_plane;
  connect(placement_, qOverload<int>(&QComboBox::currentIndexChanged), this, [this](int i) {
    session_->settings.placement = static_cast<Placement>(placement_->itemData(i).toInt());
  });
  bar->addWidget(placement_);
  bar->addAction(tr("Colour"), this, [this] {
    const Color c = session_->color;
    const QColor q = QColorDialog::getColor(QColor::fromRgbF(c.r, c.g, c.b), this);
    if (q.isValid()) session_->color = {q.redF(), q.greenF(), q.blueF()};
  });
  bar->addAction(tr("Reset view"), this, [this] {
    view_->camera_controller().reset(session_->bounds());
    view_->render();
  });
}

void MainWindow::build_status_bar() {
  statusBar()->addPermanentWidget(prompt_label_);
  statusBar()->addPermanentWidget(cursor_label_);
  statusBar()->addPermanentWidget(stroke_label_);
  statusBar()->addPermanentWidget(triangles_label_);
}

void MainWindow::set_mode(ToolMode mode) {
  if (mode != view_->mode()) {
    landmark_tool_->cancel();
    geodesic_tool_->cancel();
  }
  view_->set_mode(mode);
  knot_tool_->show(mode == ToolMode::edit);
  if (mode == ToolMode::landmark) {
    landmarks_panel_->show();
    landmarks_panel_->raise();
  }
  for (QAction* a : modes_->actions())
    if (a->data().toInt() == static_cast<int>(mode)) a->setChecked(true);
  on_planes_changed();
}

void MainWindow::set_stroke_style(StrokeStyle style) {
  style_ = style;
  on_strokes_changed();
}

bool MainWindow::save_screenshot(const QString& path) {
  view_->render();
  return view_->grabFramebuffer().save(path, "PNG");
}

void MainWindow::dragEnterEvent(QDragEnterEvent* event) {
  if (event->mimeData()->hasUrls()) event->acceptProposedAction();
}

void MainWindow::dropEvent(QDropEvent* event) {
  for (const QUrl& url : event->mimeData()->urls()) {
    const QString path = url.toLocalFile();
    if (path.isEmpty()) continue;
    if (path.endsWith(".sketch.json")) {
      if (files_->may_close()) files_->open(path);
      break;
    }
    files_->add_mesh(path);  // an unreadable file gets a message naming it
  }
  event->acceptProposedAction();
}

void MainWindow::closeEvent(QCloseEvent* event) {
  if (!files_->may_close()) {
    event->ignore();
    return;
  }
  // A load still running is of no use now: cancelled, it ends within milliseconds (waiting
  // for it to finish could take seconds with a large scan).
  jobs_->cancel_all();
  jobs_->wait();
  files_->remove_recovery();
  event->accept();
}

void MainWindow::on_meshes_changed() {
  actors_->clear_meshes();
  std::size_t triangles = 0;
  double build_ms = 0;
  // Meshes are drawn where their transforms put them (surface i is scan i).
  int surface = 0;
  for (const LoadedScan& s : session_->scans()) {
    actors_->add_mesh(s.surface, session_->scene().placement(surface++));
    triangles += s.mesh->triangle_count();
    build_ms += s.build_ms;
  }
  triangles_label_->setText(tr("%1 triangles, BVH %2 ms").arg(triangles).arg(build_ms, 0, 'f', 1));
  if (first_frame_ && !session_->scans().empty()) {
    view_->camera_controller().reset(session_->bounds());
    first_frame_ = false;
  }
  on_planes_changed();
  view_->request_render();
}

void MainWindow::on_planes_changed() {
  std::vector<DrawingPlane> planes;
  for (const DocumentPlane& p : session_->document().planes)
    planes.push_back(p.plane);
  actors_->set_planes(planes, session_->active_plane, session_->bounds());
  if (view_->mode() == ToolMode::plane && !planes.empty())
    gizmo_->show(planes[session_->active_plane], session_->bounds());
  else
    gizmo_->hide();
  view_->request_render();
}

void MainWindow::on_strokes_changed() {
  std::vector<DisplayCurve> curves;
  const auto selected = annotations_panel_->selected_stroke();
  const auto& strokes = session_->document().strokes;
  for (std::size_t i = 0; i < strokes.size(); ++i) {
    const DrawnStroke& s = strokes[i];
    if (!session_->document().shown(s.info)) continue;  // its category is hidden
    for (const auto& piece : evaluate_curve_geometry(s.curve, s.width, 8)) {
      DisplayCurve c;
      for (const CurvePoint& p : piece) {
        c.points.push_back(p.position);
        c.widths.push_back(p.width);
      }
      c.color = {s.color.r, s.color.g, s.color.b};
      c.selected = selected == i;
      curves.push_back(std::move(c));
    }
  }
  // Curves without samples (imported, geodesics): their bound polylines, in their category's
  // colour, as wide as a thin stroke.
  const Document& doc = session_->document();
  const double width = 0.003 * length(session_->bounds().diagonal());
  for (const SurfaceCurve& sc : doc.curves) {
    if (!doc.shown(sc.info) || sc.path.points.size() < 2) continue;
    DisplayCurve c;
    for (const SurfaceHit& h : sc.path.points)
      c.points.push_back(h.point);
    if (sc.path.closed) c.points.push_back(sc.path.points.front().point);
    c.widths.assign(c.points.size(), width);
    const Category* category = doc.category(sc.info.category);
    const Color color = category ? category->color : sc.color;
    c.color = {color.r, color.g, color.b};
    curves.push_back(std::move(c));
  }
  const Camera cam = view_->camera();
  actors_->set_strokes(curves, style_, normalize(cam.focal_point - cam.position));
  view_->request_render();
}

void MainWindow::on_picked(double x, double y, ToolMode mode) {
  const Camera cam = view_->camera();
  const auto stroke = session_->stroke_at(cam, x, y, 8.0);
  if (mode == ToolMode::erase) {
    if (erase_point(x, y)) return;
    if (!stroke || !session_->document().shown(session_->document().strokes[*stroke].info)) return;
    if (session_->document().locked(session_->document().strokes[*stroke].info)) {
      statusBar()->showMessage(tr("That stroke's category is locked"), 4000);
      return;
    }
    session_->undo_stack()->push(new DeleteStrokeCommand(*session_, *stroke));
    return;
  }
  if (closed_curves_->choosing_side()) {
    const auto hit = session_->scene().intersect(cam.ray(x, y), SurfaceFilter::meshes_only());
    closed_curves_->pick(hit ? &*hit : nullptr);
    return;
  }
  annotations_panel_->select_stroke(stroke);
  plane_panel_->set_picked(session_->scene().intersect(cam.ray(x, y)));
  on_strokes_changed();
}

bool MainWindow::erase_point(double x, double y) {
  const Document& doc = session_->document();
  const auto p = point_under_pointer(doc.markups, view_->camera(), x, y, 8.0,
                                     [&](const Markup& m) { return doc.shown(m.info); });
  if (!p) return false;
  const Markup& m = doc.markups[p->markup];
  if (doc.locked(m.info)) {
    statusBar()->showMessage(tr("That markup's category is locked"), 4000);
    return true;
  }
  if (m.info.id == landmark_tool_->active_template()) {
    landmark_tool_->place_again(p->point);
    return true;
  }
  const QString what = m.info.label.empty()
                           ? tr("Delete %1").arg(markup_kind_name(m.kind))
                           : tr("Delete \"%1\"").arg(QString::fromStdString(m.info.label));
  session_->undo_stack()->push(new MarkupCommand(*session_, m.info.id, std::nullopt, what));
  return true;
}

int MainWindow::selected_annotation() const {
  return annotations_panel_->selected_id();
}

bool MainWindow::close_selected() {
  return closed_curves_->close(selected_annotation());
}

void MainWindow::on_camera_moved() {
  if (style_ != StrokeStyle::ribbon) return;
  const Camera cam = view_->camera();
  actors_->set_view_direction(normalize(cam.focal_point - cam.position));
}

void MainWindow::on_hovered(double x, double y) {
  const auto hit = session_->scene().intersect(view_->camera().ray(x, y));
  if (!hit) {
    cursor_label_->clear();
    return;
  }
  cursor_label_->setText(tr("surface %1 (%2, %3, %4)")
                             .arg(hit->surface)
                             .arg(hit->point.x, 0, 'g', 5)
                             .arg(hit->point.y, 0, 'g', 5)
                             .arg(hit->point.z, 0, 'g', 5));
}

void MainWindow::update_title() {
  const QString name =
      session_->path().isEmpty() ? tr("untitled") : QFileInfo(session_->path()).fileName();
  setWindowTitle(tr("%1%2 — sketch3d").arg(name, session_->modified() ? "*" : ""));
}

}  // namespace sketch::gui
