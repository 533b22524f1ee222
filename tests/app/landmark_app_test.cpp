// SPDX-License-Identifier: GPL-3.0-or-later
// The Landmark, Line, Angle and Geodesic tools and the Close command in the real app, with real
// mouse and key events under a virtual X server: a template walked through (place, skip, place
// again, reorder), a landmark dragged over the surface, lines, angles, erasing, a geodesic
// through clicked points, straightening and closing a stroke, projecting a curve; and every step
// undone and redone, giving back the document's JSON byte for byte.
#include <QAction>
#include <QApplication>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QPushButton>
#include <QSignalSpy>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QTest>
#include <QTreeWidget>

#include <cmath>
#include <fstream>
#include <numbers>

#include "annotation_commands.h"
#include "annotations_panel.h"
#include "app_test_input.h"
#include "app_test_support.h"
#include "app_test_window.h"
#include "document_files.h"
#include "geodesic_tool.h"
#include "landmark_tool.h"
#include "landmarks_panel.h"
#include "main_window.h"
#include "markup_actors.h"
#include "session.h"
#include "sketch/annotations/measurements.h"
#include "sketch/document/document.h"

using namespace sketch;
using namespace sketch::gui;
using sketch::testing::click;
using sketch::testing::send_mouse;

namespace {

std::string json_of(const Session& s) {
  return document_to_json(s.document(), "/");
}

/// The point lies on the unit sphere (the tessellation's chords are within 1e-3 of it).
bool on_sphere(const SurfaceHit& h) {
  const double r = length(h.point);
  return h.surface == 0 && h.triangle >= 0 && r > 0.998 && r < 1.0 + 1e-6;
}

QPushButton* button(QWidget* panel, const QString& text) {
  for (QPushButton* b : panel->findChildren<QPushButton*>())
    if (b->text() == text) return b;
  qFatal("no button %s", qPrintable(text));
}

/// Undoes every step back to the first state, checking each, then redoes them all.
void check_undo_redo(Session& session, const std::vector<std::string>& states) {
  for (std::size_t i = states.size() - 1; i > 0; --i) {
    session.undo_stack()->undo();
    QCOMPARE(QString::fromStdString(json_of(session)), QString::fromStdString(states[i - 1]));
  }
  for (std::size_t i = 1; i < states.size(); ++i) {
    session.undo_stack()->redo();
    QCOMPARE(QString::fromStdString(json_of(session)), QString::fromStdString(states[i]));
  }
}

}  // namespace

class LandmarkAppTest : public QObject {
  Q_OBJECT
 private:
  QTemporaryDir dir_;
  QString sphere_;

  std::unique_ptr<MainWindow> open_sphere() { return testing::window_on(sphere_); }

  static QPointF centre(QWidget* v, double dx = 0, double dy = 0) {
    return {0.5 * v->width() + dx, 0.5 * v->height() + dy};
  }

 private slots:
  void initTestCase() {
    QVERIFY(dir_.isValid());
    sphere_ = testing::write_unit_sphere(dir_.path() + "/sphere.off", 48, 96);
  }

  void aTemplateIsWalkedThroughAndEveryStepUndoes() {
    auto w = open_sphere();
    QWidget* v = &w->view();
    Session& session = w->session();
    const QString path = dir_.path() + "/skull.txt";
    std::ofstream(path.toStdString())
        << "# four cranial landmarks\nnasion\nbregma\nlambda\ngonion\n";
    qputenv("SKETCH3D_NO_DIALOGS", "1");  // ctest sets it too
    qputenv("SKETCH3D_TEMPLATE", path.toUtf8());
    std::vector<std::string> states{json_of(session)};

    QTest::keyClick(w.get(), Qt::Key_L);  // the Landmark tool
    QCOMPARE(w->view().mode(), ToolMode::landmark);
    QVERIFY(w->landmarks_panel().isVisible());
    QTest::mouseClick(button(&w->landmarks_panel(), "Load template…"), Qt::LeftButton);
    states.push_back(json_of(session));
    QCOMPARE(session.document().markups.size(), std::size_t{1});
    const int id = session.document().markups[0].info.id;
    QCOMPARE(w->landmark_tool().active_template(), id);
    QCOMPARE(w->landmark_tool().prompt(), QString("1 of 4: nasion"));
    QVERIFY(w->landmarks_panel().prompt()->text().contains("skull — 1 of 4: nasion"));

    click(v, centre(v));  // nasion
    states.push_back(json_of(session));
    const Markup* m = &session.document().markups[0];
    QVERIFY(m->points[0].position && on_sphere(*m->points[0].position));
    QVERIFY(std::abs(m->points[0].position->point.z - 1) < 2e-3);  // facing the camera
    QCOMPARE(w->landmark_tool().prompt(), QString("2 of 4: bregma"));

    QTest::keyClick(w.get(), Qt::Key_N);  // skip bregma
    states.push_back(json_of(session));
    m = &session.document().markups[0];
    QVERIFY(m->points[1].skipped && !m->points[1].position);
    QCOMPARE(w->landmark_tool().prompt(), QString("3 of 4: lambda"));

    click(v, centre(v, 60, -40));  // lambda
    states.push_back(json_of(session));
    QCOMPARE(w->landmark_tool().prompt(), QString("4 of 4: gonion"));

    // Place nasion again, elsewhere: the walk then comes back to gonion.
    w->landmarks_panel().list()->setCurrentRow(0);
    QTest::mouseClick(button(&w->landmarks_panel(), "Place again"), Qt::LeftButton);
    states.push_back(json_of(session));
    QCOMPARE(w->landmark_tool().prompt(), QString("1 of 4: nasion"));
    click(v, centre(v, -50, 30));
    states.push_back(json_of(session));
    m = &session.document().markups[0];
    QVERIFY(m->points[0].position->point.x < -0.1);
    QCOMPARE(w->landmark_tool().prompt(), QString("4 of 4: gonion"));
    QVERIFY(w->landmarks_panel().list()->item(3)->text().startsWith("▶"));

    // Reorder: gonion up one, before lambda.
    w->landmarks_panel().list()->setCurrentRow(3);
    QTest::mouseClick(button(&w->landmarks_panel(), "Up"), Qt::LeftButton);
    states.push_back(json_of(session));
    m = &session.document().markups[0];
    QCOMPARE(QString::fromStdString(m->points[2].name), QString("gonion"));
    QCOMPARE(w->landmark_tool().prompt(), QString("3 of 4: gonion"));
    click(v, centre(v, 20, 70));  // gonion
    states.push_back(json_of(session));
    QCOMPARE(w->landmark_tool().prompt(), QString("4 landmarks: 3 placed, 1 skipped"));

    // Drag lambda over the sphere: it slides on the surface; the drag is one undo step.
    const Vec3d lambda_before = session.document().markups[0].points[3].position->point;
    const QPointF from = centre(v, 60, -40);
    send_mouse(v, QEvent::MouseButtonPress, from, Qt::LeftButton);
    for (int i = 1; i <= 10; ++i)
      send_mouse(v, QEvent::MouseMove, from + QPointF(-6 * i, 4 * i), Qt::LeftButton);
    send_mouse(v, QEvent::MouseButtonRelease, from + QPointF(-60, 40), Qt::LeftButton);
    states.push_back(json_of(session));
    m = &session.document().markups[0];
    QCOMPARE(m->points.size(), std::size_t{4});  // moved, not added
    const SurfaceHit& lambda = *m->points[3].position;
    QVERIFY(on_sphere(lambda));
    QVERIFY(length(lambda.point - lambda_before) > 0.1);
    QVERIFY(std::abs(lambda.point.x) < 0.03 && std::abs(lambda.point.y) < 0.03);  // the centre

    // Skipped points leave Slicer as "undefined" and come back skipped (our extension).
    check_undo_redo(session, states);
  }

  void linesAnglesAndErasing() {
    auto w = open_sphere();
    QWidget* v = &w->view();
    Session& session = w->session();
    std::vector<std::string> states{json_of(session)};
    QTest::keyClick(w.get(), Qt::Key_L);
    click(v, centre(v));  // no template: a landmark of its own
    states.push_back(json_of(session));
    QCOMPARE(session.document().markups.size(), std::size_t{1});
    QCOMPARE(QString::fromStdString(session.document().markups[0].info.label), QString("L1"));

    QTest::keyClick(w.get(), Qt::Key_M);  // Line
    click(v, centre(v, -80, 0));
    QCOMPARE(w->landmark_tool().pending_points(), std::size_t{1});
    QCOMPARE(session.document().markups.size(), std::size_t{1});
    click(v, centre(v, 80, 0));
    states.push_back(json_of(session));
    QTest::keyClick(w.get(), Qt::Key_A);  // Angle
    click(v, centre(v, -70, 50));
    click(v, centre(v, 0, -40));  // (a press on a placed point would drag it)
    click(v, centre(v, 70, 50));
    states.push_back(json_of(session));
    const auto& markups = session.document().markups;
    QCOMPARE(markups.size(), std::size_t{3});
    QCOMPARE(markups[1].kind, MarkupKind::line);
    QCOMPARE(markups[2].kind, MarkupKind::angle);
    const auto rows = measure_document(session.document(), &session.scene());
    QCOMPARE(rows.size(), std::size_t{3});
    const Vec3d a = markups[1].points[0].position->point, b = markups[1].points[1].position->point;
    QVERIFY(rows[1].length && std::abs(*rows[1].length - length(b - a)) < 1e-12);
    QVERIFY(rows[2].angle_deg && *rows[2].angle_deg > 20 && *rows[2].angle_deg < 180);

    // Erase the line by its end; the Erase tool leaves the rest.
    QTest::keyClick(w.get(), Qt::Key_E);
    click(v, centre(v, 80, 0));
    states.push_back(json_of(session));
    QCOMPARE(markups.size(), std::size_t{2});
    QCOMPARE(markups[1].kind, MarkupKind::angle);
    QCOMPARE(session.document().next_id, 4);  // the line's id stays retired
    check_undo_redo(session, states);
  }

  void categoriesShowHideLockAndRename() {
    auto w = open_sphere();
    QWidget* v = &w->view();
    Session& session = w->session();
    AnnotationsPanel& panel = w->annotations_panel();
    const auto* actors = w->findChild<MarkupActors*>();
    QVERIFY(actors);
    std::vector<std::string> states{json_of(session)};
    QTest::keyClick(w.get(), Qt::Key_L);
    click(v, centre(v));
    states.push_back(json_of(session));
    click(v, centre(v, 80, 0));
    states.push_back(json_of(session));
    QCOMPARE(actors->sphere_count(), std::size_t{2});
    QVERIFY(panel.add_category("bone"));
    states.push_back(json_of(session));
    QVERIFY(!panel.add_category("bone"));  // one of that name already
    QVERIFY(panel.set_annotation_category(1, "bone"));
    states.push_back(json_of(session));
    QVERIFY(panel.set_annotation_text(1, "nasion", "on the midline", "adult, left"));
    states.push_back(json_of(session));
    QCOMPARE(session.document().markups[0].info.tags, (std::vector<std::string>{"adult", "left"}));

    // The tree: "bone" with landmark 1 under it, "(no category)" with landmark 2.
    QTreeWidget* tree = panel.tree();
    QCOMPARE(tree->topLevelItemCount(), 2);
    QTreeWidgetItem* bone = tree->topLevelItem(0);
    QCOMPARE(bone->text(0), QString("bone"));
    QCOMPARE(bone->childCount(), 1);
    QCOMPARE(bone->child(0)->text(0), QString("nasion · landmarks #1"));
    // Unticking Shown hides its landmark; ticking it shows it again. The item ticked outlives
    // its own change (a tree rebuilt inside setCheckState deleted it under Qt's feet): the
    // rebuild waits for the event loop, and then shows the new state.
    const int mark = Qt::UserRole + 77;
    bone->setData(AnnotationsPanel::name_column, mark, "this item");
    bone->setCheckState(AnnotationsPanel::shown_column, Qt::Unchecked);
    states.push_back(json_of(session));
    QVERIFY(!session.document().categories[0].visible);
    QCOMPARE(actors->sphere_count(), std::size_t{1});
    QCOMPARE(tree->topLevelItem(0)->data(AnnotationsPanel::name_column, mark).toString(),
             QString("this item"));
    QCoreApplication::processEvents();
    QVERIFY(tree->topLevelItem(0)->data(AnnotationsPanel::name_column, mark).isNull());
    QCOMPARE(tree->topLevelItem(0)->checkState(AnnotationsPanel::shown_column), Qt::Unchecked);
    tree->topLevelItem(0)->setCheckState(AnnotationsPanel::shown_column, Qt::Checked);
    states.push_back(json_of(session));
    QCOMPARE(actors->sphere_count(), std::size_t{2});
    // Locked: the Erase tool and a drag leave it alone, and no landmark lands on top of it.
    tree->topLevelItem(0)->setCheckState(AnnotationsPanel::locked_column, Qt::Checked);
    states.push_back(json_of(session));
    const std::string locked = json_of(session);
    send_mouse(v, QEvent::MouseButtonPress, centre(v), Qt::LeftButton);
    send_mouse(v, QEvent::MouseMove, centre(v, -40, 0), Qt::LeftButton);
    send_mouse(v, QEvent::MouseButtonRelease, centre(v, -40, 0), Qt::LeftButton);
    QTest::keyClick(w.get(), Qt::Key_E);
    click(v, centre(v));
    QCOMPARE(QString::fromStdString(json_of(session)), QString::fromStdString(locked));
    QVERIFY(!panel.set_annotation_text(1, "moved", "", ""));
    // Renaming moves the annotations along.
    QVERIFY(panel.rename_category("bone", "cortex"));
    states.push_back(json_of(session));
    QCOMPARE(QString::fromStdString(session.document().markups[0].info.category),
             QString("cortex"));
    QVERIFY(!panel.rename_category("cortex", ""));
    // The filter keeps the rows that match.
    QTest::keyClicks(panel.filter(), "L2");
    int rows = 0;
    for (QTreeWidgetItemIterator it(tree); *it; ++it)
      if (!(*it)->data(0, Qt::UserRole).isNull()) ++rows;
    QCOMPARE(rows, 1);
    check_undo_redo(session, states);
  }

  void theGeodesicToolJoinsClickedPointsOverTheSurface() {
    auto w = open_sphere();
    QWidget* v = &w->view();
    Session& session = w->session();
    GeodesicTool& tool = w->geodesic_tool();
    std::vector<std::string> states{json_of(session)};
    QTest::keyClick(w.get(), Qt::Key_G);
    QCOMPARE(w->view().mode(), ToolMode::geodesic);
    click(v, centre(v, -90, 20));
    QCOMPARE(tool.stop_count(), std::size_t{1});
    QTest::keyClick(w.get(), Qt::Key_Return);  // one point: nothing to add yet
    QCOMPARE(session.document().curves.size(), std::size_t{0});
    click(v, centre(v, 90, -30));
    QCOMPARE(tool.stop_count(), std::size_t{2});
    // The preview shows at once; the exact path replaces it.
    QVERIFY(tool.path().points.size() >= 2);
    const double preview = tool.path().length();
    tool.wait();
    QVERIFY(tool.exact());
    const SurfacePath exact = tool.path();
    const SurfaceHit a = exact.points.front(), b = exact.points.back();
    QVERIFY(on_sphere(a) && on_sphere(b));
    for (const SurfaceHit& h : exact.points)
      QVERIFY(on_sphere(h));
    // The great circle's arc, less the tessellation's shortfall; never below the chord, never
    // above the preview (a path on the surface too).
    const double arc = std::acos(dot(normalize(a.point), normalize(b.point)));
    QVERIFY2(std::abs(exact.length() - arc) < 0.005 * arc,
             qPrintable(QString("%1 vs arc %2").arg(exact.length()).arg(arc)));
    QVERIFY(exact.length() > length(b.point - a.point));
    QVERIFY(exact.length() <= preview * (1 + 1e-9));
    // Dragging the second point: the path follows, the same number of points.
    send_mouse(v, QEvent::MouseButtonPress, centre(v, 90, -30), Qt::LeftButton);
    tool.wait();  // the drag's trees, built on a worker thread from the press
    for (int i = 1; i <= 6; ++i) {
      send_mouse(v, QEvent::MouseMove, centre(v, 90 - 5 * i, -30 + 15 * i), Qt::LeftButton);
      QVERIFY(tool.exact());  // at once, from the trees kept for the drag: no solve to wait for
    }
    send_mouse(v, QEvent::MouseButtonRelease, centre(v, 60, 60), Qt::LeftButton);
    QCOMPARE(tool.stop_count(), std::size_t{2});
    tool.wait();
    QVERIFY(tool.exact());
    const SurfaceHit moved = tool.path().points.back();
    QVERIFY(length(moved.point - b.point) > 0.1);
    QVERIFY(moved.point.y < -0.1);  // the view's y is up: the point went down the screen
    const double moved_arc = std::acos(dot(normalize(a.point), normalize(moved.point)));
    QVERIFY(std::abs(tool.path().length() - moved_arc) < 0.005 * moved_arc);
    // And back where it was: the same exact path as before.
    send_mouse(v, QEvent::MouseButtonPress, centre(v, 60, 60), Qt::LeftButton);
    send_mouse(v, QEvent::MouseMove, centre(v, 90, -30), Qt::LeftButton);
    send_mouse(v, QEvent::MouseButtonRelease, centre(v, 90, -30), Qt::LeftButton);
    tool.wait();
    QVERIFY(std::abs(tool.path().length() - exact.length()) < 1e-9);
    // A third point, taken back with Backspace.
    click(v, centre(v, 0, 80));
    QCOMPARE(tool.stop_count(), std::size_t{3});
    QTest::keyClick(w.get(), Qt::Key_Backspace);
    QCOMPARE(tool.stop_count(), std::size_t{2});
    tool.wait();
    QVERIFY(std::abs(tool.path().length() - exact.length()) < 1e-12);
    // Return adds it: a curve of origin "geodesic", measured like any other.
    QTest::keyClick(w.get(), Qt::Key_Return);
    states.push_back(json_of(session));
    QCOMPARE(tool.stop_count(), std::size_t{0});
    const auto& curves = session.document().curves;
    QCOMPARE(curves.size(), std::size_t{1});
    QCOMPARE(QString::fromStdString(curves[0].origin), QString("geodesic"));
    QVERIFY(curves[0].path == exact);
    const auto rows = measure_document(session.document(), &session.scene());
    QCOMPARE(rows.size(), std::size_t{1});
    QVERIFY(rows[0].length && std::abs(*rows[0].length - exact.length()) < 1e-12);
    // Another tool drops the path being made.
    click(v, centre(v, 30, 30));
    QTest::keyClick(w.get(), Qt::Key_D);
    QCOMPARE(tool.stop_count(), std::size_t{0});
    check_undo_redo(session, states);
  }

  void straightenPullsADrawnStrokeTautBesideIt() {
    auto w = open_sphere();
    QWidget* v = &w->view();
    Session& session = w->session();
    std::vector<std::string> states{json_of(session)};
    // A wavy stroke across the sphere's face.
    const int n = 80;
    auto point = [&](int i) {
      const double t = static_cast<double>(i) / n;
      return centre(v, (t - 0.5) * 0.3 * v->width(),
                    0.05 * v->height() * std::sin(3 * 2 * std::numbers::pi * t));
    };
    sketch::testing::drag_through(v, n, point);
    states.push_back(json_of(session));
    QCOMPARE(session.document().strokes.size(), std::size_t{1});
    const SurfacePath drawn = session.document().strokes[0].paths.at(0);
    QTest::keyClick(w.get(), Qt::Key_T);  // Edit › Straighten curve
    states.push_back(json_of(session));
    const auto& curves = session.document().curves;
    QCOMPARE(curves.size(), std::size_t{1});
    QCOMPARE(QString::fromStdString(curves[0].origin), QString("straightened"));
    QCOMPARE(session.document().strokes.size(), std::size_t{1});  // the stroke stays
    const SurfacePath& taut = curves[0].path;
    const Vec3d a = drawn.points.front().point, b = drawn.points.back().point;
    QVERIFY(length(taut.points.front().point - a) < 1e-12);
    QVERIFY(length(taut.points.back().point - b) < 1e-12);
    for (const SurfaceHit& h : taut.points)
      QVERIFY(on_sphere(h));
    // Taut over the sphere: the great circle between the ends, well short of the wavy stroke.
    const double arc = std::acos(dot(normalize(a), normalize(b)));
    QVERIFY2(std::abs(taut.length() - arc) < 0.005 * arc,
             qPrintable(QString("%1 vs arc %2").arg(taut.length()).arg(arc)));
    QVERIFY(taut.length() < 0.95 * drawn.length());
    QVERIFY(w->statusBar()->currentMessage().contains("straightened"));
    check_undo_redo(session, states);
  }

  void projectOntoSurfaceMovesAnImportedCurveOntoTheMesh() {
    auto w = open_sphere();
    Session& session = w->session();
    // An imported curve of free points hovering just above the sphere's front.
    ImportedParts parts = session.imported_parts();
    SurfaceCurve hovering;
    hovering.info.id = parts.next_id++;
    hovering.info.label = "outline";
    hovering.origin = "imported";
    for (int i = 0; i <= 30; ++i) {
      SurfaceHit h;  // on no surface: a free point
      const double x = -0.3 + 0.02 * i;
      h.point = normalize(Vec3d{x, 0.1, 1}) * 1.02;
      hovering.path.points.push_back(h);
    }
    parts.curves.push_back(hovering);
    session.undo_stack()->push(new ImportCommand(session, parts, "Import"));
    std::vector<std::string> states{json_of(session)};
    w->annotations_panel().select_id(hovering.info.id);
    QAction* project = nullptr;
    for (QAction* a : w->findChildren<QAction*>())
      if (a->text() == "&Project onto surface") project = a;
    QVERIFY(project);
    project->trigger();
    states.push_back(json_of(session));
    const auto& curves = session.document().curves;
    QCOMPARE(curves.size(), std::size_t{2});
    QCOMPARE(QString::fromStdString(curves[1].origin), QString("projected"));
    QCOMPARE(QString::fromStdString(curves[1].info.label), QString("outline (projected)"));
    for (const SurfaceHit& h : curves[1].path.points)
      QVERIFY(on_sphere(h));
    QVERIFY(length(curves[1].path.points.front().point - normalize(hovering.path.points[0].point)) <
            2e-3);
    const QString said = w->statusBar()->currentMessage();
    QVERIFY2(said.contains("31 points moved"), qPrintable(said));
    check_undo_redo(session, states);
  }

  void theCloseCommandClosesTheSelectedStroke() {
    auto w = open_sphere();
    QWidget* v = &w->view();
    Session& session = w->session();
    std::vector<std::string> states{json_of(session)};
    // Three quarters of a loop: it stays open when drawn.
    const int n = 90;
    auto point = [&](int i) {
      const double t = 1.5 * std::numbers::pi * i / n;
      return centre(v, 0.12 * v->width() * std::cos(t), 0.12 * v->height() * std::sin(t));
    };
    sketch::testing::drag_through(v, n, point);
    states.push_back(json_of(session));
    QCOMPARE(session.document().strokes.size(), std::size_t{1});
    QVERIFY(!session.document().strokes[0].closed);
    QTest::keyClick(w.get(), Qt::Key_C);
    states.push_back(json_of(session));
    const DrawnStroke& s = session.document().strokes[0];
    QVERIFY(s.closed && s.paths.size() == 1 && s.paths[0].closed);
    const auto rows = measure_document(session.document(), &session.scene());
    QCOMPARE(QString::fromStdString(rows[0].kind), QString("closed"));
    QVERIFY2(rows[0].area && *rows[0].area > 0.05, rows[0].note.c_str());
    QVERIFY(!w->close_selected());  // closed already: a message, nothing changes
    QCOMPARE(QString::fromStdString(json_of(session)), QString::fromStdString(states.back()));
    // Edit › Length unit › micrometres: the document's unit, shown with the stroke's length.
    QAction* um = nullptr;
    for (QAction* a : w->findChildren<QAction*>())
      if (a->text() == "micrometres (um)") um = a;
    QVERIFY(um);
    um->trigger();
    states.push_back(json_of(session));
    QCOMPARE(QString::fromStdString(session.document().unit), QString("um"));
    // The stroke's length, in the Annotations panel, is in the new unit.
    QString stroke_row;
    for (QTreeWidgetItemIterator it(w->annotations_panel().tree()); *it; ++it)
      if ((*it)->text(0).contains("stroke #")) stroke_row = (*it)->text(0);
    QVERIFY2(stroke_row.endsWith(" um"), qPrintable(stroke_row));
    check_undo_redo(session, states);
  }
};

QTEST_MAIN(LandmarkAppTest)
#include "landmark_app_test.moc"
