// SPDX-License-Identifier: GPL-3.0-or-later
// Geodesics in the app, with real clicks and keys under a virtual X server: a distance field
// from a landmark on a sphere against the great circle; the Geodesic tool on the bundled scan,
// a geodesic and a Line between the same two points, the geodesic no shorter than the chord and
// equal to what the measurements table computes for the line; the README's picture of both.
#include <QAction>
#include <QDir>
#include <QDockWidget>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSignalSpy>
#include <QStatusBar>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>

#include <algorithm>
#include <cmath>
#include <memory>

#include "annotations_panel.h"
#include "app_test_input.h"
#include "app_test_support.h"
#include "app_test_window.h"
#include "distance_view.h"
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
  void aDistanceFieldFromALandmarkOnASphere() {
    QTemporaryDir dir;
    const QString sphere = testing::write_unit_sphere(dir.path() + "/sphere.off", 48, 96);
    auto w = testing::window_on(sphere);
    QWidget* v = &w->view();
    QTest::keyClick(w.get(), Qt::Key_L);
    click(v, QPointF(0.5 * v->width(), 0.5 * v->height()));
    const Document& doc = w->session().document();
    QCOMPARE(doc.markups.size(), std::size_t{1});
    const Vec3d landmark = doc.markups[0].points[0].position->point;
    w->annotations_panel().select_id(doc.markups[0].info.id);
    QAction* show = nullptr;
    for (QAction* a : w->findChildren<QAction*>())
      if (a->text() == "&Distance from selection") show = a;
    QVERIFY(show);
    show->trigger();
    DistanceView& field = w->distance_view();
    field.wait();
    QVERIFY(field.shown());
    // One distance per vertex: the great circle's arc from the landmark, within the heat
    // method's error on this tessellation (a few percent; the source moves to a vertex).
    const TriangleMesh& mesh = w->session().scene().mesh(0);
    QCOMPARE(field.distances().size(), mesh.positions.size());
    double worst = 0;
    for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
      const Vec3d p(mesh.positions[i]);
      const double arc = std::acos(std::clamp(dot(normalize(p), normalize(landmark)), -1.0, 1.0));
      QVERIFY(std::isfinite(field.distances()[i]));
      if (arc > 0.3) worst = std::max(worst, std::abs(field.distances()[i] - arc) / arc);
    }
    QVERIFY2(worst < 0.06, qPrintable(QString("worst relative error %1").arg(worst)));
    // Iso-lines at a round spacing: about ten of them up to the far side (pi away).
    QCOMPARE(field.spacing(), 0.5);
    QVERIFY(field.iso_line_cells() > 100);
    QVERIFY(w->statusBar()->currentMessage().contains("iso-lines every 0.5"));
    field.hide();
    QVERIFY(!field.shown());
  }

  void aGeodesicBesideItsChordOnTheScan() {
    auto w = sketch::testing::view_only_on(SKETCH_SAMPLE_SCAN, 1100, 760, 1.3);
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
    // Saved as a curve of type surface_path: the bound path, with its Bézier beside it.
    QTemporaryDir dir;
    const QString saved = dir.filePath("geodesic.sketch.json");
    QVERIFY(w->files().save_to(saved));
    QFile file(saved);
    QVERIFY(file.open(QIODevice::ReadOnly));
    const QJsonObject curve = QJsonDocument::fromJson(file.readAll())["annotations"][0].toObject();
    QCOMPARE(curve["origin"].toString(), QString("geodesic"));
    QCOMPARE(curve["curve"]["type"].toString(), QString("surface_path"));
    const QJsonArray segments = curve["curve"]["segments"].toArray();
    QVERIFY(!segments.isEmpty());
    const QJsonArray first = segments[0].toArray()[0].toArray();
    QVERIFY(length(Vec3d{first[0].toDouble(), first[1].toDouble(), first[2].toDouble()} -
                   path.points.front().point) < 1e-12 * diagonal);
    QCOMPARE(load_document(saved.toStdString()).curves.at(0).path, path);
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
    // The panel solves it on a worker thread: at first the cell is empty, saying so.
    panel->refresh();
    QTableWidget* table = panel->table();
    auto line_cell = [&]() -> QTableWidgetItem* {
      for (int r = 0; r < table->rowCount(); ++r)
        if (table->item(r, MeasurementsPanel::kind)->text() == "line")
          return table->item(r, MeasurementsPanel::along_surface);
      return nullptr;
    };
    QVERIFY(line_cell());
    QVERIFY(line_cell()->text().isEmpty());
    QVERIFY(table->item(line_cell()->row(), MeasurementsPanel::kind)
                ->toolTip()
                .contains(kSurfaceLengthPending));
    panel->wait();
    QVERIFY(!panel->solving());
    QVERIFY(line_cell());
    const double shown = line_cell()->data(Qt::UserRole).toDouble();
    QVERIFY2(std::abs(shown - *geodesic.length) < 1e-9 * *geodesic.length,
             qPrintable(QString("%1 vs %2").arg(shown).arg(*geodesic.length)));
    QVERIFY(!table->item(line_cell()->row(), MeasurementsPanel::kind)
                 ->toolTip()
                 .contains(kSurfaceLengthPending));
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

    // The distance from the line's two points over the scan, with its iso-lines.
    w->annotations_panel().select_id(line.info.id);
    DistanceView& field = w->distance_view();
    QVERIFY(field.show_from(line.info.id));
    field.wait();
    QVERIFY(field.shown() && field.iso_line_cells() > 0);
    QTest::qWait(100);
    w->view().render();
    const QImage coloured = w->grab().toImage();
    QVERIFY(coloured.save(QString(SKETCH_ACTUAL_DIR) + "/distance-on-scan.png"));
    if (qEnvironmentVariableIsSet("SKETCH3D_UPDATE_SCREENSHOTS"))
      QVERIFY(coloured.save(QString(SKETCH_SOURCE_DIR) + "/docs/images/distance-on-scan.png"));
    // The colour map shows: blue near the points, red far away (the far end of the tail).
    const QImage map = w->view().grabFramebuffer().convertToFormat(QImage::Format_RGB32);
    int near = 0, far = 0;
    for (int y = 0; y < map.height(); ++y)
      for (int x = 0; x < map.width(); ++x) {
        const QRgb c = map.pixel(x, y);
        near += qBlue(c) > qRed(c) + 80 && qBlue(c) > qGreen(c) + 40;
        far += qRed(c) > qBlue(c) + 80 && qRed(c) > 150 && qGreen(c) < 200;
      }
    QVERIFY2(near > 500 && far > 50, qPrintable(QString("%1 %2").arg(near).arg(far)));
  }
};

QTEST_MAIN(GeodesicAppTest)
#include "geodesic_app_test.moc"
