// SPDX-License-Identifier: GPL-3.0-or-later
// Annotations shown in the app, with real mouse events under a virtual X server: a closed loop
// drawn on a mesh is filled with its region, markups of a version-2 document are drawn, and the
// Measurements panel lists every annotation (copied as CSV); a picture for the README.
#include <vtkActor.h>
#include <vtkActorCollection.h>
#include <vtkMassProperties.h>
#include <vtkPolyData.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <QAction>
#include <QApplication>
#include <QClipboard>
#include <QDir>
#include <QFile>
#include <QHeaderView>
#include <QMenu>
#include <QMenuBar>
#include <QMouseEvent>
#include <QPushButton>
#include <QSignalSpy>
#include <QStatusBar>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>
#include <numbers>
#include <optional>
#include <sstream>

#include "annotations_panel.h"
#include "app_test_input.h"
#include "app_test_support.h"
#include "document_files.h"
#include "geodesic/surface_distances.h"
#include "landmarks_panel.h"
#include "main_window.h"
#include "markup_actors.h"
#include "measurements_panel.h"
#include "plane_panel.h"
#include "region_actors.h"
#include "session.h"
#include "sketch/annotations/measurements.h"
#include "sketch/document/document.h"

using namespace sketch;
using namespace sketch::gui;

namespace {

const char* kHeader =
    "id,kind,label,category,length,surface_length,chord,area,perimeter,angle,points";

using sketch::testing::send_mouse;

/// Drags the left button around an ellipse centred at (cx, cy) (fractions of the view), radii
/// (rx, ry) (fractions of its width and height), ending 0.5% of a turn short of the start (the
/// ends about 3 px apart: the stroke closes).
void drag_loop(QWidget* v, double cx, double cy, double rx, double ry) {
  const int n = 120;
  auto point = [&](int i) {
    const double a = 2 * std::numbers::pi * 0.995 * i / n;
    return QPointF((cx + rx * std::cos(a)) * v->width(), (cy + ry * std::sin(a)) * v->height());
  };
  sketch::testing::drag_through(v, n, point);
}

/// Where the ray through (fx, fy) (fractions of the view) meets a mesh of the scene.
std::optional<SurfaceHit> mesh_hit(MainWindow& w, double fx, double fy) {
  SketchView& v = w.view();
  const PenSample s = v.to_display(fx * v.width(), fy * v.height());
  return w.session().scene().intersect(v.camera().ray(s.x, s.y), SurfaceFilter::meshes_only());
}

Markup markup(MarkupKind kind, const std::string& label, const std::string& category,
              std::vector<ControlPoint> points) {
  Markup m;
  m.kind = kind;
  m.info.label = label;
  m.info.category = category;
  m.points = std::move(points);
  m.color = {0.2, 0.5, 1.0};
  return m;
}

/// The table's row showing annotation `id`, or -1.
int row_of(QTableWidget* t, int id) {
  for (int r = 0; r < t->rowCount(); ++r)
    if (t->item(r, MeasurementsPanel::id)->data(Qt::UserRole).toInt() == id) return r;
  return -1;
}

double polydata_area(vtkPolyData* p) {
  vtkNew<vtkMassProperties> mass;
  mass->SetInputData(p);
  mass->Update();
  return mass->GetSurfaceArea();
}

/// View › Measurements, as the user shows the panel.
void show_measurements(MainWindow& w) {
  for (QAction* menu : w.menuBar()->actions()) {
    if (menu->text() != "&View") continue;
    for (QAction* a : menu->menu()->actions())
      if (a->text() == "Measurements") {
        QVERIFY(!a->isChecked());
        a->trigger();
        QTRY_VERIFY(w.findChild<MeasurementsPanel*>()->isVisible());
        return;
      }
  }
  QFAIL("no View › Measurements");
}

bool in_renderer(vtkRenderer* r, vtkActor* a) {
  return a && r->GetActors()->IsItemPresent(a) != 0 && a->GetVisibility();
}

}  // namespace

class MeasurementsAppTest : public QObject {
  Q_OBJECT
 private:
  QTemporaryDir dir_;
  QString sphere_;

  /// A window with `meshes` loaded (as a new document), waiting until it opened.
  static std::unique_ptr<MainWindow> window(const QStringList& meshes, QSize size,
                                            bool default_plane) {
    auto w = std::make_unique<MainWindow>();
    w->resize(size);
    w->show();
    QSignalSpy opened(&w->files(), &DocumentFiles::opened);
    w->files().new_document(meshes, {}, default_plane);
    if (!opened.wait(60000)) qFatal("the mesh did not load");
    QTest::qWait(50);
    return w;
  }

  std::unique_ptr<MainWindow> open_sphere(bool measurements = true) {
    auto w = window({sphere_}, {1000, 760}, false);
    if (measurements) show_measurements(*w);
    Camera c;
    c.position = {0, 0, 6};
    c.focal_point = {0, 0, 0};
    c.view_up = {0, 1, 0};
    c.view_angle = 30;
    w->view().camera_controller().apply(c);
    w->view().render();
    return w;
  }

  /// Saves the window's document, adds `markups` and `categories` to it on disk (version 2),
  /// gives stroke i the category `stroke_categories[i]` and the label "<category> patch", and
  /// opens it again in the window, as File › Open does.
  static void add_and_reopen(MainWindow& w, const QString& path, std::vector<Markup> markups,
                             std::vector<Category> categories,
                             const std::vector<std::string>& stroke_categories) {
    QVERIFY(w.files().save_to(path));
    Document doc = load_document(path.toStdString());
    for (Markup& m : markups)
      doc.markups.push_back(std::move(m));
    for (Category& c : categories)
      doc.categories.push_back(std::move(c));
    for (std::size_t i = 0; i < doc.strokes.size() && i < stroke_categories.size(); ++i) {
      doc.strokes[i].info.category = stroke_categories[i];
      doc.strokes[i].info.label = stroke_categories[i] + " patch";
    }
    number_annotations(doc);
    save_document(doc, path.toStdString());
    QSignalSpy opened(&w.files(), &DocumentFiles::opened);
    w.files().open(path);
    QVERIFY(opened.wait(60000));
    QCOMPARE(w.session().document().file_version(), 2);
  }

 private slots:
  void initTestCase() {
    QVERIFY(dir_.isValid());
    sphere_ = testing::write_unit_sphere(dir_.path() + "/sphere.off", 48, 96);
  }

  // A loop drawn on the sphere, then a landmark template (one point skipped) and a line added
  // to the saved document, which is opened again: the panel lists the three, the loop's region
  // is drawn filled with exactly the measured area, the markups are drawn, and Copy and Ctrl+C
  // put the table on the clipboard as CSV.
  void aDocumentsAnnotationsAreDrawnAndMeasured() {
    auto w = open_sphere();
    drag_loop(&w->view(), 0.5, 0.5, 0.12, 0.12);
    QCOMPARE(w->session().document().strokes.size(), std::size_t{1});
    QVERIFY(w->session().document().strokes[0].closed);
    const auto nasion = mesh_hit(*w, 0.5, 0.3), bregma = mesh_hit(*w, 0.42, 0.62);
    const auto a = mesh_hit(*w, 0.35, 0.45), b = mesh_hit(*w, 0.62, 0.55);
    QVERIFY(nasion && bregma && a && b);
    const Color patch{0.1, 0.8, 0.4};
    add_and_reopen(*w, dir_.path() + "/annotated.sketch.json",
                   {markup(MarkupKind::landmarks, "skull", "bone",
                           {{"nasion", nasion}, {"bregma", bregma}, {"lambda", std::nullopt}}),
                    markup(MarkupKind::line, "width", "", {{"a", a}, {"b", b}})},
                   {{"patch", patch, "the region"}, {"bone", {0.9, 0.9, 0.8}, ""}}, {"patch"});
    const Session& session = w->session();
    QCOMPARE(session.document().markups.size(), std::size_t{2});
    // As the panel measures: with the exact geodesics for lines and open curves.
    geodesic::SurfaceDistances along(session.scene());
    const auto rows =
        measure_document(session.document(), &session.scene(), nullptr, along.function());
    QCOMPARE(rows.size(), std::size_t{3});
    QCOMPARE(rows[0].kind, std::string("closed"));
    QVERIFY2(rows[0].area, rows[0].note.c_str());

    // The panel: one row per annotation, as measure_document has them, after its refresh.
    auto* panel = w->findChild<MeasurementsPanel*>();
    QVERIFY(panel);
    QVERIFY(panel->isVisible());
    QTableWidget* table = panel->table();
    QTRY_COMPARE_WITH_TIMEOUT(table->rowCount(), 3, 2000);
    QCOMPARE(table->horizontalHeaderItem(MeasurementsPanel::area)->text(), QString("area (mm²)"));
    QCOMPARE(table->horizontalHeaderItem(MeasurementsPanel::length)->text(),
             QString("length (mm)"));
    for (const Measurement& m : rows) {
      const int r = row_of(table, m.id);
      QVERIFY2(r >= 0, qPrintable(QString("no row for annotation %1").arg(m.id)));
      QCOMPARE(table->item(r, MeasurementsPanel::kind)->text(), QString::fromStdString(m.kind));
      QCOMPARE(table->item(r, MeasurementsPanel::label)->text(), QString::fromStdString(m.label));
      QCOMPARE(table->item(r, MeasurementsPanel::category)->text(),
               QString::fromStdString(m.category));
      const QVariant length = table->item(r, MeasurementsPanel::length)->data(Qt::UserRole);
      QCOMPARE(length.isValid(), m.length.has_value());
      if (m.length) QCOMPARE(length.toDouble(), *m.length);
    }
    const int loop = row_of(table, rows[0].id);
    const QTableWidgetItem* area_item = table->item(loop, MeasurementsPanel::area);
    QCOMPARE(area_item->data(Qt::UserRole).toDouble(), *rows[0].area);
    QCOMPARE(area_item->text(), QString::number(*rows[0].area, 'g', 6));

    // The region: drawn in its category's colour, its faces' area the measured area.
    auto* regions = w->findChild<RegionActors*>();
    QVERIFY(regions);
    QCOMPARE(regions->count(), std::size_t{1});
    vtkActor* region = regions->actor(rows[0].id);
    QVERIFY(in_renderer(w->view().renderer(), region));
    double colour[3];
    region->GetProperty()->GetColor(colour);
    QCOMPARE(colour[0], patch.r);
    QCOMPARE(colour[1], patch.g);
    QCOMPARE(colour[2], patch.b);
    const double drawn = polydata_area(regions->polydata(rows[0].id));
    QVERIFY2(std::abs(drawn - *rows[0].area) <= 1e-6 * *rows[0].area,
             qPrintable(QString("drawn %1, measured %2")
                            .arg(drawn, 0, 'g', 17)
                            .arg(*rows[0].area, 0, 'g', 17)));

    // The markups: a sphere per placed point (two landmarks, the line's two), the line, names.
    auto* markups = w->findChild<MarkupActors*>();
    QVERIFY(markups);
    QCOMPARE(markups->sphere_count(), std::size_t{4});
    QCOMPARE(markups->polyline_count(), std::size_t{1});
    QCOMPARE(markups->labels(), (std::vector<std::string>{"nasion", "bregma"}));
    for (const auto& actor : markups->actors())
      QVERIFY(in_renderer(w->view().renderer(), actor));

    // Copy, then Ctrl+C in the table: the CSV of the rows.
    std::ostringstream expected;
    write_measurements_csv(rows, expected);
    QApplication::clipboard()->clear();
    auto* copy = panel->findChild<QPushButton*>();
    QVERIFY(copy && copy->text() == "Copy");
    QTest::mouseClick(copy, Qt::LeftButton);
    QString text = QApplication::clipboard()->text();
    QCOMPARE(text.section('\n', 0, 0), QString(kHeader));
    QCOMPARE(text, QString::fromStdString(expected.str()));
    QApplication::clipboard()->setText("nothing");
    table->setFocus();
    table->setCurrentCell(loop, MeasurementsPanel::label);
    QTest::keyClick(table, Qt::Key_C, Qt::ControlModifier);
    QCOMPARE(QApplication::clipboard()->text(), QString::fromStdString(expected.str()));

    // Export CSV… (no dialog under SKETCH3D_NO_DIALOGS): next to the document.
    panel->export_action()->trigger();
    QFile csv(dir_.path() + "/annotated.measurements.csv");
    QVERIFY(csv.open(QIODevice::ReadOnly));
    QCOMPARE(QString::fromUtf8(csv.readAll()), QString::fromStdString(expected.str()));
  }

  // The panel and the regions follow the document. The panel starts hidden and measures
  // nothing then; View › Measurements shows it, measured. A new loop shows after the refresh
  // (not at once: refreshes are throttled, two strokes give one); undo takes row and region
  // away, redo brings them back without cutting the region again.
  void thePanelAndTheRegionsFollowTheDocument() {
    auto w = open_sphere(false);
    auto* panel = w->findChild<MeasurementsPanel*>();
    auto* regions = w->findChild<RegionActors*>();
    QVERIFY(!panel->isVisible());
    const int hidden = panel->refresh_count();
    drag_loop(&w->view(), 0.5, 0.5, 0.12, 0.12);
    QCOMPARE(regions->count(), std::size_t{1});
    QTest::qWait(400);
    QCOMPARE(panel->refresh_count(), hidden);
    show_measurements(*w);
    QTRY_COMPARE_WITH_TIMEOUT(panel->table()->rowCount(), 1, 2000);
    QCOMPARE(panel->refresh_count(), hidden + 1);

    drag_loop(&w->view(), 0.5, 0.5, 0.05, 0.05);
    drag_loop(&w->view(), 0.5, 0.5, 0.03, 0.03);
    QCOMPARE(w->session().document().strokes.size(), std::size_t{3});
    QCOMPARE(regions->count(), std::size_t{3});
    QCOMPARE(regions->cuts(), std::size_t{3});
    QCOMPARE(panel->table()->rowCount(), 1);  // not yet
    QTRY_COMPARE_WITH_TIMEOUT(panel->table()->rowCount(), 3, 2000);
    QCOMPARE(panel->refresh_count(), hidden + 2);  // both strokes in one refresh
    const double big = polydata_area(regions->polydata(1));
    const double small = polydata_area(regions->polydata(2));
    QVERIFY2(small < 0.3 * big, qPrintable(QString("areas %1 and %2").arg(small).arg(big)));

    w->session().undo_stack()->undo();
    QCOMPARE(regions->count(), std::size_t{2});
    QVERIFY(!regions->actor(3));
    QTRY_COMPARE_WITH_TIMEOUT(panel->table()->rowCount(), 2, 2000);
    w->session().undo_stack()->redo();
    QCOMPARE(regions->count(), std::size_t{3});
    QVERIFY(in_renderer(w->view().renderer(), regions->actor(3)));
    QCOMPARE(regions->cuts(), std::size_t{3});  // the same stroke again: kept, not cut again
    QTRY_COMPARE_WITH_TIMEOUT(panel->table()->rowCount(), 3, 2000);
    // Selecting a stroke redraws the strokes, not the regions.
    w->annotations_panel().select_stroke(0);
    QCOMPARE(regions->cuts(), std::size_t{3});
  }

  // A closed curve that cannot bound a region (its points do not join along the mesh) is not
  // drawn, and says why once in the status bar, however often the document changes.
  void aCurveThatBoundsNoRegionSaysWhyOnce() {
    auto w = open_sphere();
    const auto p0 = mesh_hit(*w, 0.45, 0.45), p1 = mesh_hit(*w, 0.55, 0.45),
               p2 = mesh_hit(*w, 0.5, 0.55);
    QVERIFY(p0 && p1 && p2);
    const QString path = dir_.path() + "/bad.sketch.json";
    QVERIFY(w->files().save_to(path));
    Document doc = load_document(path.toStdString());
    SurfaceCurve c;
    c.origin = "imported";
    c.path.points = {*p0, *p1, *p2};  // far apart: not a walk across adjacent triangles
    c.path.closed = true;
    doc.curves.push_back(c);
    number_annotations(doc);
    save_document(doc, path.toStdString());
    auto* regions = w->findChild<RegionActors*>();
    QSignalSpy said(regions, &RegionActors::message);
    QSignalSpy opened(&w->files(), &DocumentFiles::opened);
    w->files().open(path);
    QVERIFY(opened.wait(60000));
    QCOMPARE(regions->count(), std::size_t{0});
    QCOMPARE(said.count(), 1);
    QVERIFY2(w->statusBar()->currentMessage().contains("bounds no region"),
             qPrintable(w->statusBar()->currentMessage()));
    // Other changes (a stroke drawn, undone, redone): nothing more said of that curve.
    drag_loop(&w->view(), 0.5, 0.5, 0.05, 0.05);
    w->session().undo_stack()->undo();
    w->session().undo_stack()->redo();
    int about_it = 0;
    for (const auto& m : said)
      about_it += m.at(0).toString().startsWith("Annotation 1 ");
    QCOMPARE(about_it, 1);
  }

  // The README's picture: the bundled dragon with two drawn loops filled with their regions, a
  // few landmarks and a line, and the Measurements panel, grabbed from the real window.
  void annotatedScanForTheReadme() {
    auto w = window({QString(SKETCH_SAMPLE_SCAN)}, {1280, 900}, true);
    show_measurements(*w);
    // The Annotations tree has the right side to itself.
    w->plane_panel().hide();
    w->landmarks_panel().hide();
    w->set_stroke_style(StrokeStyle::tube);
    QTest::qWait(50);
    // The view is smaller with the panel: reset it (Home), then a little nearer.
    w->view().camera_controller().reset(w->session().bounds());
    w->view().camera_controller().zoom(1.35);
    const Camera camera = w->view().camera();
    w->view().render();
    // Two loops where the scan is whole: the bound paths walk the mesh between samples, and
    // loops across the scan's cracks do not close. Tried at a few places, in order, each one
    // undone unless it closed and bounds a region.
    const Color colours[] = {{0.95, 0.35, 0.1}, {0.1, 0.45, 0.95}};
    std::vector<std::pair<double, double>> tried = {{0.35, 0.55}, {0.575, 0.425}};
    for (double y = 0.4; y < 0.76; y += 0.025)
      for (double x = 0.3; x < 0.72; x += 0.025)
        tried.emplace_back(x, y);
    auto* regions = w->findChild<RegionActors*>();
    std::vector<std::pair<double, double>> kept;
    for (const auto& [cx, cy] : tried) {
      for (const double r : {0.05, 0.04}) {
        if (kept.size() == 2) break;
        if (!kept.empty() && std::hypot(cx - kept[0].first, cy - kept[0].second) < 0.2) break;
        bool on_dragon = true;
        for (int i = 0; i < 16 && on_dragon; ++i) {
          const double a = 2 * std::numbers::pi * i / 16;
          on_dragon = mesh_hit(*w, cx + r * std::cos(a), cy + 1.5 * r * std::sin(a)).has_value();
        }
        if (!on_dragon) continue;
        w->session().color = colours[kept.size()];
        drag_loop(&w->view(), cx, cy, r, 1.5 * r);
        const DrawnStroke& s = w->session().document().strokes.back();
        // (A bound path much longer than the curve took a detour: its region would not be
        // the patch inside the loop.)
        if (s.closed && regions->actor(s.info.id) && s.paths[0].length() < 1.2 * s.length()) {
          kept.emplace_back(cx, cy);
          break;
        }
        w->session().undo_stack()->undo();
      }
    }
    const auto& strokes = w->session().document().strokes;
    QCOMPARE(strokes.size(), std::size_t{2});
    std::vector<ControlPoint> points;
    // Landmarks where the dragon is (the nearest hit within 2% of the view of each place).
    const std::pair<const char*, std::pair<double, double>> named[] = {{"snout", {0.17, 0.33}},
                                                                       {"eye", {0.225, 0.25}},
                                                                       {"crest", {0.64, 0.345}},
                                                                       {"tail fin", {0.79, 0.41}},
                                                                       {"fore foot", {0.32, 0.82}}};
    for (const auto& [name, at] : named) {
      std::optional<SurfaceHit> hit;
      for (int ring = 0; ring <= 4 && !hit; ++ring)
        for (int k = 0; k < std::max(1, 8 * ring) && !hit; ++k) {
          const double a = 2 * std::numbers::pi * k / std::max(1, 8 * ring);
          hit = mesh_hit(*w, at.first + 0.005 * ring * std::cos(a),
                         at.second + 0.005 * ring * std::sin(a));
        }
      QVERIFY2(hit, name);
      points.push_back({name, hit});
    }
    const Color gold{1.0, 0.8, 0.15};
    Markup line = markup(MarkupKind::line, "eye to tail", "", {points[1], points[3]});
    line.color = {0.9, 0.3, 0.8};
    Markup angle = markup(MarkupKind::angle, "jaw", "", {points[0], points[1], points[2]});
    angle.color = {0.3, 0.9, 0.6};
    add_and_reopen(*w, dir_.path() + "/dragon.sketch.json",
                   {markup(MarkupKind::landmarks, "dragon", "landmarks", points), line, angle},
                   {{"chest", {0.95, 0.45, 0.2}, "the patch on the chest"},
                    {"back", {0.3, 0.6, 1.0}, "the patch on the back"},
                    {"landmarks", gold, "anatomical landmarks"}},
                   {"chest", "back"});
    w->view().camera_controller().apply(camera);
    QCOMPARE(regions->count(), std::size_t{2});
    auto* panel = w->findChild<MeasurementsPanel*>();
    QTRY_COMPARE_WITH_TIMEOUT(panel->table()->rowCount(), 5, 5000);
    QVERIFY(panel->isVisible());
    panel->wait();  // the line's surface length, solved in the background
    const int line_row = panel->table()->findItems("eye to tail", Qt::MatchExactly).value(0)->row();
    QVERIFY(panel->table()
                ->item(line_row, MeasurementsPanel::along_surface)
                ->data(Qt::UserRole)
                .isValid());
    w->annotations_panel().select_stroke(std::nullopt);
    QTest::qWait(100);
    w->view().render();

    const QImage shot = w->grab().toImage();
    QDir().mkpath(SKETCH_ACTUAL_DIR);
    QVERIFY(shot.save(QString(SKETCH_ACTUAL_DIR) + "/annotated-scan.png"));
    if (qEnvironmentVariableIsSet("SKETCH3D_UPDATE_SCREENSHOTS"))
      QVERIFY(shot.save(QString(SKETCH_SOURCE_DIR) + "/docs/images/annotated-scan.png"));

    // The regions are filled: many pixels of the view take their category's colour; the
    // landmarks show in theirs.
    const QImage view = w->view().grabFramebuffer().convertToFormat(QImage::Format_RGB32);
    auto near = [](QRgb p, const Color& c, double tolerance) {
      const double sum = qRed(p) + qGreen(p) + qBlue(p) + 1e-9, csum = c.r + c.g + c.b;
      return std::abs(qRed(p) / sum - c.r / csum) + std::abs(qGreen(p) / sum - c.g / csum) +
                 std::abs(qBlue(p) / sum - c.b / csum) <
             tolerance;
    };
    int chest = 0, landmark = 0;
    for (int y = 0; y < view.height(); ++y)
      for (int x = 0; x < view.width(); ++x) {
        chest += near(view.pixel(x, y), {0.95, 0.45, 0.2}, 0.08);
        landmark += near(view.pixel(x, y), gold, 0.08);
      }
    QVERIFY2(chest > 2000, qPrintable(QString("%1 pixels of the chest's colour").arg(chest)));
    QVERIFY2(landmark > 200,
             qPrintable(QString("%1 pixels of the landmarks' colour").arg(landmark)));
  }
};

QTEST_MAIN(MeasurementsAppTest)
#include "measurements_app_test.moc"
