// SPDX-License-Identifier: GPL-3.0-or-later
// The Edit tool with real mouse events under a virtual X server: a curve drawn on the bundled
// scan, K, a knot dragged over the surface; the saved curve's bound polyline stays on the mesh,
// the other knots stay, one undo gives back the document. The README's picture of an edited
// curve with its knots and handles (SKETCH3D_UPDATE_SCREENSHOTS=1 writes it into docs/images).
#include <QDir>
#include <QDockWidget>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>
#include <memory>

#include "annotations_panel.h"
#include "app_test_input.h"
#include "app_test_support.h"
#include "app_test_window.h"
#include "document_files.h"
#include "knot_tool.h"
#include "main_window.h"
#include "session.h"
#include "sketch/document/document.h"
#include "sketch/editing/knot_editing.h"
#include "sketch_view.h"

using namespace sketch;
using namespace sketch::gui;
using sketch::testing::send_mouse;

class EditAppTest : public QObject {
  Q_OBJECT
 private slots:
  void aKnotDraggedOnTheScanKeepsTheCurveOnIt() {
    auto w = sketch::testing::view_only_on(SKETCH_SAMPLE_SCAN, 1000, 720, 1.4);
    SketchView* v = &w->view();
    // A wave over the dragon's body.
    sketch::testing::drag_through(v, 80, [&](int i) {
      const double t = i / 80.0;
      return QPointF((0.36 + 0.3 * t) * v->width(), (0.52 + 0.04 * std::sin(7 * t)) * v->height());
    });
    Session& session = w->session();
    QCOMPARE(session.document().strokes.size(), std::size_t{1});
    const DrawnStroke drawn = session.document().strokes[0];
    QVERIFY(!drawn.paths.empty() && drawn.paths[0].points.size() > 10);
    const std::vector<Knot> before = knots(drawn);
    QVERIFY(before.size() >= 3);
    const std::string original = document_to_json(session.document(), "/");

    // Edit: the knots of the selected stroke are shown; drag the middle one upwards.
    v->setFocus();
    QTest::keyClick(w.get(), Qt::Key_K);
    QCOMPARE(v->mode(), ToolMode::edit);
    QCOMPARE(w->knot_tool().knots_shown(), before.size());
    const std::size_t k = before.size() / 2;
    const Vec3d at = v->camera().to_display(before[k].position);
    const QPointF from(at.x / v->devicePixelRatioF(),
                       (v->height() * v->devicePixelRatioF() - at.y) / v->devicePixelRatioF());
    send_mouse(v, QEvent::MouseButtonPress, from, Qt::LeftButton);
    QVERIFY(w->knot_tool().dragging());
    for (int i = 1; i <= 15; ++i)
      send_mouse(v, QEvent::MouseMove, from + QPointF(0, -2.0 * i), Qt::LeftButton);
    send_mouse(v, QEvent::MouseButtonRelease, from + QPointF(0, -30), Qt::LeftButton);

    const DrawnStroke& edited = session.document().strokes[0];
    QVERIFY(edited.edited);
    const std::vector<Knot> after = knots(edited);
    QCOMPARE(after.size(), before.size());
    for (std::size_t i = 0; i < after.size(); ++i)
      if (i != k) QCOMPARE(after[i].position, before[i].position);
    QVERIFY(length(after[k].position - before[k].position) > 1e-4);
    // Every point of the saved curve's bound polyline is on the scan.
    QTemporaryDir dir;
    const QString path = dir.filePath("edited.sketch.json");
    QVERIFY(w->files().save_to(path));
    const Document saved = load_document(path.toStdString());
    const Scene& scene = session.scene();
    const double diagonal = length(session.bounds().diagonal());
    QVERIFY(saved.strokes.at(0).edited);
    for (const SurfaceHit& h : saved.strokes[0].paths.at(0).points) {
      const auto s = scene.snap(h.point);
      QVERIFY2(s && s->residual <= 1e-5 * diagonal,
               qPrintable(QString("a path point %1 off the scan").arg(s ? s->residual : -1)));
    }
    // The drag is one undo step.
    session.undo_stack()->undo();
    QCOMPARE(QString::fromStdString(document_to_json(session.document(), "/")),
             QString::fromStdString(original));
    session.undo_stack()->redo();
    QVERIFY(session.document().strokes[0].edited);

    // The picture: nearer, so the knots and handles read.
    w->view().camera_controller().zoom(2.0);
    QTest::qWait(100);
    v->render();
    const QImage shot = w->grab().toImage();
    QDir().mkpath(SKETCH_ACTUAL_DIR);
    QVERIFY(shot.save(QString(SKETCH_ACTUAL_DIR) + "/edited-curve.png"));
    if (qEnvironmentVariableIsSet("SKETCH3D_UPDATE_SCREENSHOTS"))
      QVERIFY(shot.save(QString(SKETCH_SOURCE_DIR) + "/docs/images/edited-curve.png"));
  }
};

QTEST_MAIN(EditAppTest)
#include "edit_app_test.moc"
