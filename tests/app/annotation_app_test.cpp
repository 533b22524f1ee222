// SPDX-License-Identifier: GPL-3.0-or-later
// Annotating in the app with real mouse events under a virtual X server: a stroke whose ends
// meet closes and bounds a region; undo and redo give back identical documents.
#include <QAction>
#include <QApplication>
#include <QDoubleSpinBox>
#include <QMouseEvent>
#include <QPointF>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>
#include <fstream>
#include <numbers>

#include "annotation_import.h"
#include "annotations_panel.h"
#include "app_test_input.h"
#include "app_test_support.h"
#include "app_test_window.h"
#include "closed_curves.h"
#include "document_files.h"
#include "main_window.h"
#include "session.h"
#include "sketch/annotations/measurements.h"
#include "sketch/document/document.h"
#include "sketch/mesh/ply_file.h"
#include "stroke_style_fields.h"

using namespace sketch;
using namespace sketch::gui;

namespace {

using sketch::testing::send_mouse;

/// Drags the left button around an ellipse centred in the view, stopping `gap` of the way
/// short of a full turn.
void drag_loop(QWidget* v, double gap) {
  const double cx = 0.5 * v->width(), cy = 0.5 * v->height();
  const double rx = 0.12 * v->width(), ry = 0.12 * v->height();
  const int n = 120;
  auto point = [&](int i) {
    const double a = 2 * std::numbers::pi * (1 - gap) * i / n;
    return QPointF(cx + rx * std::cos(a), cy + ry * std::sin(a));
  };
  sketch::testing::drag_through(v, n, point);
}

/// The area of a mesh's triangles, in world units.
double area_of(const TriangleMesh& m) {
  double area = 0;
  for (const auto& t : m.triangles) {
    const Vec3d a = m.world_position(t[0]), b = m.world_position(t[1]), c = m.world_position(t[2]);
    area += 0.5 * length(cross(b - a, c - a));
  }
  return area;
}

std::string json_of(const Session& s) {
  return document_to_json(s.document(), "/");
}

}  // namespace

class AnnotationAppTest : public QObject {
  Q_OBJECT
 private:
  QTemporaryDir dir_;
  QString sphere_;

  std::unique_ptr<MainWindow> open_sphere() { return testing::window_on(sphere_); }

 private slots:
  void initTestCase() {
    QVERIFY(dir_.isValid());
    sphere_ = testing::write_unit_sphere(dir_.path() + "/sphere.off", 48, 96);
  }

  void aLoopWhoseEndsMeetClosesAndBoundsARegion() {
    auto w = open_sphere();
    const std::string before = json_of(w->session());
    drag_loop(&w->view(), 0.005);  // the ends about 3 px apart
    const auto& strokes = w->session().document().strokes;
    QCOMPARE(strokes.size(), std::size_t{1});
    QVERIFY(strokes[0].closed);
    QCOMPARE(strokes[0].info.id, 1);
    QVERIFY(strokes[0].paths.size() == 1 && strokes[0].paths[0].closed);
    const auto rows = measure_document(w->session().document(), &w->session().scene());
    QCOMPARE(rows.size(), std::size_t{1});
    QCOMPARE(QString::fromStdString(rows[0].kind), QString("closed"));
    QVERIFY2(rows[0].area.has_value(), rows[0].note.c_str());
    // The patch of the unit sphere facing the camera: more than nothing, less than half.
    QVERIFY(*rows[0].area > 0.05 && *rows[0].area < 2 * std::numbers::pi);
    const std::string after = json_of(w->session());

    // Export region… writes the patch alone; its area is the measured one.
    const QString region_file = dir_.path() + "/region.ply";
    qputenv("SKETCH3D_NO_DIALOGS", "1");
    qputenv("SKETCH3D_REGION_OUT", region_file.toUtf8());
    w->annotations_panel().select_id(1);
    w->annotations_panel().export_region_dialog();
    const TriangleMesh patch = read_ply_file(region_file.toStdString());
    QVERIFY(patch.triangle_count() > 10);
    const double patch_area = area_of(patch);
    QVERIFY2(std::abs(patch_area - *rows[0].area) < 1e-6 * *rows[0].area,
             qPrintable(QString("%1 vs %2").arg(patch_area).arg(*rows[0].area)));
    QCOMPARE(QString::fromStdString(json_of(w->session())), QString::fromStdString(after));

    // Edit › Region side (R), then a click outside the loop: the region is the other side.
    QApplication::setActiveWindow(w.get());
    QTest::keyClick(w.get(), Qt::Key_R);
    QCOMPARE(w->view().mode(), ToolMode::select);
    QVERIFY(w->closed_curves().choosing_side());
    testing::click(&w->view(), QPointF(0.5 * w->view().width(), 0.75 * w->view().height()));
    QVERIFY(strokes[0].region && strokes[0].region->seed);
    const auto other = measure_document(w->session().document(), &w->session().scene());
    QVERIFY2(other[0].area.has_value(), other[0].note.c_str());
    // The two sides make the whole sphere (its tessellation's area, a little under 4 pi).
    const TriangleMesh& sphere = *w->session().scans()[0].mesh;
    const double sphere_area = area_of(sphere);
    QVERIFY(*other[0].area > 2 * std::numbers::pi);
    QVERIFY2(std::abs(*other[0].area + *rows[0].area - sphere_area) < 1e-6 * sphere_area,
             qPrintable(
                 QString("%1 + %2 vs %3").arg(*other[0].area).arg(*rows[0].area).arg(sphere_area)));
    w->session().undo_stack()->undo();
    QCOMPARE(QString::fromStdString(json_of(w->session())), QString::fromStdString(after));

    // Undo gives back the document as it was, byte for byte (the id goes back too); redo
    // gives back the closed stroke with the same id.
    w->session().undo_stack()->undo();
    QCOMPARE(QString::fromStdString(json_of(w->session())), QString::fromStdString(before));
    w->session().undo_stack()->redo();
    QCOMPARE(QString::fromStdString(json_of(w->session())), QString::fromStdString(after));
  }

  void importingSlicerMarkupsSnapsFlagsAndUndoes() {
    auto w = open_sphere();
    Session& session = w->session();
    const QString path = dir_.path() + "/points.mrk.json";
    std::ofstream(path.toStdString())
        << R"({"markups": [{"type": "Fiducial", "coordinateSystem": "LPS", "controlPoints": [
             {"label": "near", "position": [0, 0, 1.01]},
             {"label": "far", "position": [0, 0, 1.5]}]}]})";
    const std::string before = json_of(session);
    qputenv("SKETCH3D_NO_DIALOGS", "1");  // ctest sets it too
    qputenv("SKETCH3D_IMPORT", path.toUtf8());
    QAction* import = nullptr;
    for (QAction* a : w->findChildren<QAction*>())
      if (a->text() == "&Import annotations…") import = a;
    QVERIFY(import);
    import->trigger();
    const auto& markups = session.document().markups;
    QCOMPARE(markups.size(), std::size_t{1});
    QCOMPARE(markups[0].points.size(), std::size_t{2});
    // The near point is snapped onto the sphere; the far one keeps its place, unbound.
    const SurfaceHit& near = *markups[0].points[0].position;
    QCOMPARE(near.surface, 0);
    QVERIFY(std::abs(length(near.point) - 1) < 2e-3);
    const SurfaceHit& far = *markups[0].points[1].position;
    QCOMPARE(far.surface, kViewPlane);
    QCOMPARE(far.point.z, 1.5);
    auto* importer = w->findChild<AnnotationImport*>();
    QVERIFY2(importer->last_summary().startsWith("1 annotation, 2 points: 2 snapped"),
             qPrintable(importer->last_summary()));
    QVERIFY(importer->last_summary().contains("1 flagged"));
    QVERIFY(importer->last_summary().contains("\"far\""));
    const std::string after = json_of(session);
    session.undo_stack()->undo();
    QCOMPARE(QString::fromStdString(json_of(session)), QString::fromStdString(before));
    session.undo_stack()->redo();
    QCOMPARE(QString::fromStdString(json_of(session)), QString::fromStdString(after));

    // A broken file: a message naming it, and the document as it was.
    const QString bad = dir_.path() + "/bad.mrk.json";
    std::ofstream(bad.toStdString()) << R"({"markups": [{"type": "Fiducial", "controlPoints": [)";
    const int steps = session.undo_stack()->count();
    QVERIFY(!importer->import_file(bad));
    QCOMPARE(session.undo_stack()->count(), steps);
    QCOMPARE(QString::fromStdString(json_of(session)), QString::fromStdString(after));
  }

  void anImportedCurveCloses() {
    auto w = open_sphere();
    Session& session = w->session();
    const QString path = dir_.path() + "/curve.mrk.json";
    std::ofstream(path.toStdString())
        << R"({"markups": [{"type": "Curve", "coordinateSystem": "LPS", "controlPoints": [
             {"position": [0.3, 0, 0.954]}, {"position": [0, 0.3, 0.954]},
             {"position": [-0.3, 0, 0.954]}, {"position": [0, -0.3, 0.954]}]}]})";
    QVERIFY(w->findChild<AnnotationImport*>()->import_file(path));
    QCOMPARE(session.document().curves.size(), std::size_t{1});
    QVERIFY(!session.document().curves[0].path.closed);
    const std::string open = json_of(session);
    const int id = session.document().curves[0].info.id;
    w->annotations_panel().select_id(id);
    QCOMPARE(w->selected_annotation(), id);
    QApplication::setActiveWindow(w.get());
    QTest::keyClick(w.get(), Qt::Key_C);
    const SurfaceCurve& c = session.document().curves[0];
    QVERIFY(c.path.closed);
    const auto rows = measure_document(session.document(), &session.scene());
    QCOMPARE(QString::fromStdString(rows[0].kind), QString("closed"));
    // The cap inside the four points, about the square they span on the sphere.
    QVERIFY2(rows[0].area && *rows[0].area > 0.15 && *rows[0].area < 0.3, rows[0].note.c_str());
    QVERIFY(!w->close_selected());  // closed already
    session.undo_stack()->undo();
    QCOMPARE(QString::fromStdString(json_of(session)), QString::fromStdString(open));
  }

  void aLoopWithAGapStaysOpen() {
    auto w = open_sphere();
    drag_loop(&w->view(), 0.08);  // about 40 px apart
    const auto& strokes = w->session().document().strokes;
    QCOMPARE(strokes.size(), std::size_t{1});
    QVERIFY(!strokes[0].closed);
    QCOMPARE(QString::fromStdString(measure_document(w->session().document())[0].kind),
             QString("curve"));
  }

  // The Annotations panel is where a stroke is selected and styled (there is no Strokes panel):
  // a stroke just drawn is selected there; its width typed in is one undo step; a click on
  // empty space clears the selection and a click on the stroke selects its row again.
  void theAnnotationsPanelSelectsAndStylesStrokes() {
    auto w = open_sphere();
    drag_loop(&w->view(), 0.08);
    Session& session = w->session();
    QCOMPARE(session.document().strokes.size(), std::size_t{1});
    AnnotationsPanel& panel = w->annotations_panel();
    QCOMPARE(panel.selected_stroke(), std::optional<std::size_t>(0));
    QCOMPARE(panel.selected_id(), session.document().strokes[0].info.id);
    QDoubleSpinBox* width = panel.stroke_style()->width();
    QVERIFY(width->isEnabled());
    QVERIFY(std::abs(width->value() - session.document().strokes[0].width) < 1e-6);  // 6 decimals
    const std::string before = json_of(session);
    width->setFocus();
    width->selectAll();
    QTest::keyClicks(width, "0.0125");
    QTest::keyClick(width, Qt::Key_Return);
    QCOMPARE(session.document().strokes[0].width, 0.0125);
    session.undo_stack()->undo();
    QCOMPARE(QString::fromStdString(json_of(session)), QString::fromStdString(before));
    QVERIFY(std::abs(width->value() - session.document().strokes[0].width) < 1e-6);  // follows undo
    // Picking in the view: nothing under the pointer in a corner, the stroke on its ring.
    QWidget* v = &w->view();
    v->setFocus();
    QTest::keyClick(w.get(), Qt::Key_S);  // the Select tool
    QTest::mouseClick(v, Qt::LeftButton, {}, QPoint(5, 5));
    QCOMPARE(panel.selected_stroke(), std::nullopt);
    QVERIFY(!width->isEnabled());
    const QPoint on_ring(static_cast<int>(0.62 * v->width()), v->height() / 2);
    QTest::mouseClick(v, Qt::LeftButton, {}, on_ring);
    QCOMPARE(panel.selected_stroke(), std::optional<std::size_t>(0));
    QVERIFY(width->isEnabled());
  }
};

QTEST_MAIN(AnnotationAppTest)
#include "annotation_app_test.moc"
