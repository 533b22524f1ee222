// SPDX-License-Identifier: GPL-3.0-or-later
// The Geodesic tool on the bundled scan, with real clicks and keys under a virtual X server: a
// geodesic and a Line between the same two points, the geodesic no shorter than the chord and
// equal to what the measurements table computes for the line; the README's picture of both.
#include <QDir>
#include <QDockWidget>
#include <QSignalSpy>
#include <QTableWidget>
#include <QTest>

#include <cmath>
#include <memory>

#include "app_test_input.h"
#include "document_files.h"
#include "geodesic/surface_distances.h"
#include "geodesic_tool.h"
#include "main_window.h"
#include "measurements_panel.h"
#include "session.h"
#include "sketch/annotations/measurements.h"
#include "sketch/document/document.h"
#include "sketch_view.h"

using namespace sketch;
using namespace sketch::gui;
using sketch::testing::click;

namespace {

/// Where the ray through (fx, fy) (fractions of the view) meets a mesh, searched in rings
/// around it (the dragon has gaps), with the display point it was found at.
std::optional<std::pair<QPointF, SurfaceHit>> on_scan(MainWindow& w, double fx, double fy) {
  SketchView& v = w.view();
  for (int ring = 0; ring <= 6; ++ring)
    for (int k = 0; k < std::max(1, 8 * ring); ++k) {
      const double a = 2 * M_PI * k / std::max(1, 8 * ring);
      const QPointF p((fx + 0.006 * ring * std::cos(a)) * v.width(),
                      (fy + 0.006 * ring * std::sin(a)) * v.height());
      const PenSample s = v.to_display(p.x(), p.y());
      if (auto hit =
              w.session().scene().intersect(v.camera().ray(s.x, s.y), SurfaceFilter::meshes_only()))
        return std::make_pair(p, *hit);
    }
  return std::nullopt;
}

}  // namespace

class GeodesicAppTest : public QObject {
  Q_OBJECT
 private slots:
  void aGeodesicBesideItsChordOnTheScan() {
    auto w = std::make_unique<MainWindow>();
    w->resize(1100, 760);
    w->show();
    QSignalSpy opened(&w->files(), &DocumentFiles::opened);
    w->files().new_document({QString(SKETCH_SAMPLE_SCAN)}, {}, false);
    QVERIFY(opened.wait(60000));
    QTest::qWait(50);
    // The view alone: a panel that grows with a new row would resize it under the clicks.
    for (QDockWidget* dock : w->findChildren<QDockWidget*>())
      dock->hide();
    QTest::qWait(100);  // the view takes the window's width (and the camera its viewport)
    w->view().camera_controller().reset(w->session().bounds());
    w->view().camera_controller().zoom(1.3);
    w->view().render();
    QApplication::setActiveWindow(w.get());
    QWidget* v = &w->view();
    // Two points on the dragon's flank, a fifth of the view apart.
    const auto a = on_scan(*w, 0.36, 0.52), b = on_scan(*w, 0.58, 0.46);
    QVERIFY(a && b);

    w->session().color = {1.0, 0.8, 0.1};
    QTest::keyClick(w.get(), Qt::Key_G);
    click(v, a->first);
    click(v, b->first);
    GeodesicTool& tool = w->geodesic_tool();
    QCOMPARE(tool.stop_count(), std::size_t{2});
    tool.wait();
    QVERIFY(tool.exact());
    QTest::keyClick(w.get(), Qt::Key_Return);
    w->session().color = {0.9, 0.2, 0.8};
    QTest::keyClick(w.get(), Qt::Key_M);  // the Line tool: the straight chord
    click(v, a->first);
    click(v, b->first);

    const Document& doc = w->session().document();
    QCOMPARE(doc.curves.size(), std::size_t{1});
    QCOMPARE(doc.markups.size(), std::size_t{1});
    const SurfacePath& path = doc.curves[0].path;
    const Markup& line = doc.markups[0];
    QVERIFY(length(path.points.front().point - line.points[0].position->point) < 1e-9);
    QVERIFY(length(path.points.back().point - line.points[1].position->point) < 1e-9);
    // Every point of the geodesic is on the scan.
    const Scene& scene = w->session().scene();
    const double diagonal = length(w->session().bounds().diagonal());
    for (const SurfaceHit& h : path.points) {
      const auto s = scene.snap(h.point);
      QVERIFY(s && s->residual < 1e-7 * diagonal);
    }
    // The measurements table: the line's surface length is this geodesic, above its chord.
    geodesic::SurfaceDistances along(scene);
    const auto rows = measure_document(doc, &scene, nullptr, along.function());
    QCOMPARE(rows.size(), std::size_t{2});
    const Measurement& geodesic = rows[0];
    const Measurement& chord = rows[1];
    QCOMPARE(QString::fromStdString(chord.kind), QString("line"));
    QVERIFY(chord.surface_length && geodesic.length);
    QVERIFY2(std::abs(*chord.surface_length - *geodesic.length) < 1e-9 * *geodesic.length,
             qPrintable(QString("%1 vs %2").arg(*chord.surface_length).arg(*geodesic.length)));
    QVERIFY(*geodesic.length > *chord.length);
    // The app's Measurements panel shows the same surface length in the line's row.
    auto* panel = w->findChild<MeasurementsPanel*>();
    QVERIFY(panel);
    panel->refresh();
    QTableWidget* table = panel->table();
    bool shown = false;
    for (int r = 0; r < table->rowCount(); ++r)
      if (table->item(r, MeasurementsPanel::kind)->text() == "line") {
        const QVariant along = table->item(r, MeasurementsPanel::along_surface)->data(Qt::UserRole);
        shown = std::abs(along.toDouble() - *geodesic.length) < 1e-9 * *geodesic.length;
      }
    QVERIFY(shown);
    qInfo("geodesic %.6g, chord %.6g (%.1f%% longer), %zu points", *geodesic.length, *chord.length,
          100 * (*geodesic.length / *chord.length - 1), path.points.size());

    QTest::qWait(100);
    w->view().render();
    const QImage shot = w->grab().toImage();
    QDir().mkpath(SKETCH_ACTUAL_DIR);
    QVERIFY(shot.save(QString(SKETCH_ACTUAL_DIR) + "/geodesic-on-scan.png"));
    if (qEnvironmentVariableIsSet("SKETCH3D_UPDATE_SCREENSHOTS"))
      QVERIFY(shot.save(QString(SKETCH_SOURCE_DIR) + "/docs/images/geodesic-on-scan.png"));
    // Both show: pixels of the geodesic's gold and of the line's magenta.
    const QImage view = w->view().grabFramebuffer().convertToFormat(QImage::Format_RGB32);
    int gold = 0, magenta = 0;
    for (int y = 0; y < view.height(); ++y)
      for (int x = 0; x < view.width(); ++x) {
        const QRgb p = view.pixel(x, y);
        gold += qRed(p) > 200 && qGreen(p) > 150 && qBlue(p) < 90;
        magenta += qRed(p) > 180 && qGreen(p) < 90 && qBlue(p) > 160;
      }
    QVERIFY2(gold > 40 && magenta > 40, qPrintable(QString("%1 %2").arg(gold).arg(magenta)));
  }
};

QTEST_MAIN(GeodesicAppTest)
#include "geodesic_app_test.moc"
