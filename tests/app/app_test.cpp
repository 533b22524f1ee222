// SPDX-License-Identifier: GPL-3.0-or-later
// The sketch3d window driven by real Qt events (mouse and tablet) under a virtual X server.
#include <QVTKOpenGLNativeWidget.h>
#include <QApplication>
#include <QDir>
#include <QMimeData>
#include <QMouseEvent>
#include <QProcess>
#include <QSignalSpy>
#include <QTabletEvent>
#include <QTemporaryDir>
#include <QTest>
#include <QUrl>

#include <cmath>
#include <fstream>

#include "annotations_panel.h"
#include "app_test_input.h"
#include "app_test_support.h"
#include "document_files.h"
#include "image_compare.h"
#include "main_window.h"
#include "replay.h"
#include "scan_jobs.h"
#include "session.h"
#include "sketch/bvh/mesh_bvh.h"
#include "sketch/document/document.h"
#include "sketch/mesh/off_file.h"
#include "sketch/strokes/curve.h"

using namespace sketch;
using namespace sketch::gui;

namespace {

QString write_sphere(const QString& dir) {
  return testing::write_unit_sphere(dir + "/sphere.off", 48, 96);
}

Camera front_camera() {
  Camera c;
  c.position = {0, 0, 6};
  c.focal_point = {0, 0, 0};
  c.view_up = {0, 1, 0};
  c.view_angle = 30;
  return c;
}

/// The view's widget position (logical pixels) of a point at fraction (fx, fy) of its size.
QPointF at(SketchView& v, double fx, double fy) {
  return {fx * v.width(), fy * v.height()};
}

using sketch::testing::send_mouse;

void send_tablet(QWidget* w, QEvent::Type type, QPointF pos, double pressure, int tilt_x) {
  QTabletEvent e(type, pos, w->mapToGlobal(pos.toPoint()), QTabletEvent::Stylus, QTabletEvent::Pen,
                 pressure, tilt_x, 0, 0, 0, 0, Qt::NoModifier, 1,
                 type == QEvent::TabletMove ? Qt::NoButton : Qt::LeftButton,
                 type == QEvent::TabletRelease ? Qt::NoButton : Qt::LeftButton);
  QApplication::sendEvent(w, &e);
}

std::string json_of(const Session& s) {
  return document_to_json(s.document(), "/");
}

}  // namespace

class AppTest : public QObject {
  Q_OBJECT
 private:
  QTemporaryDir dir_;
  QString sphere_;
  std::unique_ptr<TriangleMesh> mesh_;

  std::unique_ptr<MainWindow> open_sphere(const QString& doc_path = {}) {
    auto w = std::make_unique<MainWindow>();
    w->resize(900, 640);
    w->show();
    QSignalSpy opened(&w->files(), &DocumentFiles::opened);
    w->files().new_document({sphere_}, doc_path, false);
    if (!opened.wait(60000)) qFatal("the mesh did not load");
    QTest::qWait(50);
    w->view().camera_controller().apply(front_camera());
    w->view().render();
    return w;
  }

  /// Every placed point is the closest hit of its sample's camera ray, found by testing every
  /// triangle (no BVH, no scene), and lies on the unit sphere.
  void check_points_on_mesh(const DrawnStroke& s) {
    const QString wrong = testing::stroke_off_mesh(*mesh_, s, 11, 2e-3);
    QVERIFY2(wrong.isEmpty(), qPrintable(wrong));
  }

 private slots:
  void initTestCase() {
    QVERIFY(dir_.isValid());
    sphere_ = write_sphere(dir_.path());
    mesh_ = std::make_unique<TriangleMesh>(read_off_file(sphere_.toStdString()));
  }

  void mouseDragDrawsAStrokeOnTheMesh() {
    auto w = open_sphere();
    SketchView& v = w->view();
    send_mouse(&v, QEvent::MouseButtonPress, at(v, 0.35, 0.5), Qt::LeftButton);
    for (int i = 1; i <= 40; ++i)
      send_mouse(&v, QEvent::MouseMove, at(v, 0.35 + 0.3 * i / 40, 0.5 + 0.1 * std::sin(i / 6.0)),
                 Qt::LeftButton);
    send_mouse(&v, QEvent::MouseButtonRelease, at(v, 0.65, 0.5), Qt::LeftButton);
    const auto& strokes = w->session().document().strokes;
    QCOMPARE(strokes.size(), std::size_t{1});
    QCOMPARE(strokes[0].stroke.samples.size(), std::size_t{41});
    for (const PenSample& p : strokes[0].stroke.samples)
      QCOMPARE(p.pressure, 1.0);
    check_points_on_mesh(strokes[0]);
    QVERIFY(strokes[0].length() > 0.5);
    // Right-drag rotates: the camera moves, the document does not.
    const Camera before = v.camera();
    send_mouse(&v, QEvent::MouseButtonPress, at(v, 0.5, 0.5), Qt::RightButton);
    send_mouse(&v, QEvent::MouseMove, at(v, 0.6, 0.5), Qt::RightButton);
    send_mouse(&v, QEvent::MouseButtonRelease, at(v, 0.6, 0.5), Qt::RightButton);
    QVERIFY(length(v.camera().position - before.position) > 1e-3);
    QCOMPARE(w->session().document().strokes.size(), std::size_t{1});
  }

  void tabletStrokeCarriesPressureAndTilt() {
    auto w = open_sphere();
    SketchView& v = w->view();
    send_tablet(&v, QEvent::TabletPress, at(v, 0.4, 0.4), 0.2, 10);
    for (int i = 1; i <= 30; ++i)
      send_tablet(&v, QEvent::TabletMove, at(v, 0.4 + 0.2 * i / 30, 0.4 + 0.2 * i / 30),
                  0.2 + 0.7 * i / 30, 10 + i);
    send_tablet(&v, QEvent::TabletRelease, at(v, 0.6, 0.6), 0.0, 40);
    const auto& strokes = w->session().document().strokes;
    QCOMPARE(strokes.size(), std::size_t{1});
    const auto& samples = strokes[0].stroke.samples;
    QCOMPARE(samples.size(), std::size_t{31});
    QVERIFY(std::abs(samples.front().pressure - 0.2) < 1e-3);
    QVERIFY(std::abs(samples.back().pressure - 0.9) < 1e-3);
    QCOMPARE(samples.back().tilt_x, 40.0);
    check_points_on_mesh(strokes[0]);
    // Width follows pressure along the curve.
    const auto pieces = evaluate_curve(strokes[0].curve, strokes[0].projection, strokes[0].width);
    QVERIFY(!pieces.empty());
    QVERIFY(pieces.back().back().width > 2.5 * pieces.front().front().width);
  }

  void undoRedoRestoresTheDocumentExactly() {
    auto w = open_sphere();
    SketchView& v = w->view();
    const std::string empty = json_of(w->session());
    send_mouse(&v, QEvent::MouseButtonPress, at(v, 0.4, 0.45), Qt::LeftButton);
    for (int i = 1; i <= 20; ++i)
      send_mouse(&v, QEvent::MouseMove, at(v, 0.4 + 0.01 * i, 0.45), Qt::LeftButton);
    send_mouse(&v, QEvent::MouseButtonRelease, at(v, 0.6, 0.45), Qt::LeftButton);
    const std::string one = json_of(w->session());
    QVERIFY(one != empty);
    QUndoStack* undo = w->session().undo_stack();
    QCOMPARE(undo->undoText(), QString("Add stroke 1"));
    undo->undo();
    QCOMPARE(json_of(w->session()), empty);
    undo->redo();
    QCOMPARE(json_of(w->session()), one);
    // Erase mode: a click on the stroke deletes it, undoably.
    w->set_mode(ToolMode::erase);
    send_mouse(&v, QEvent::MouseButtonPress, at(v, 0.5, 0.45), Qt::LeftButton);
    send_mouse(&v, QEvent::MouseButtonRelease, at(v, 0.5, 0.45), Qt::LeftButton);
    QCOMPARE(w->session().document().strokes.size(), std::size_t{0});
    QVERIFY(undo->undoText().startsWith("Delete stroke"));
    undo->undo();
    QCOMPARE(json_of(w->session()), one);
  }

  void ctrlSSavesWithoutADialogAndReopensIdentically() {
    const QString path = dir_.path() + "/saved.sketch.json";
    auto w = open_sphere(path);
    SketchView& v = w->view();
    send_mouse(&v, QEvent::MouseButtonPress, at(v, 0.45, 0.55), Qt::LeftButton);
    for (int i = 1; i <= 25; ++i)
      send_mouse(&v, QEvent::MouseMove, at(v, 0.45 + 0.004 * i, 0.55 - 0.006 * i), Qt::LeftButton);
    send_mouse(&v, QEvent::MouseButtonRelease, at(v, 0.55, 0.4), Qt::LeftButton);
    QVERIFY(w->session().modified());
    // Xvfb has no window manager to activate windows; shortcuts need an active window.
    QApplication::setActiveWindow(w.get());
    QTest::keyClick(w.get(), Qt::Key_S, Qt::ControlModifier);
    QVERIFY(QFileInfo::exists(path));
    QVERIFY(!w->session().modified());
    const std::string saved = document_to_json(w->session().document(), dir_.path().toStdString());

    MainWindow again;
    again.show();
    QSignalSpy opened(&again.files(), &DocumentFiles::opened);
    again.files().open(path);
    QVERIFY(opened.wait(60000));
    QCOMPARE(again.session().document().strokes.size(), std::size_t{1});
    QCOMPARE(document_to_json(again.session().document(), dir_.path().toStdString()), saved);
    QCOMPARE(again.session().scans().size(), std::size_t{1});
  }

  void droppingAMeshAddsItUndoably() {
    auto w = open_sphere();
    QMimeData data;
    data.setUrls({QUrl::fromLocalFile(sphere_)});
    QDragEnterEvent enter(QPoint(10, 10), Qt::CopyAction, &data, Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(w.get(), &enter);
    QVERIFY(enter.isAccepted());
    QDropEvent drop(QPointF(10, 10), Qt::CopyAction, &data, Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(w.get(), &drop);
    w->jobs().wait();
    QCOMPARE(w->session().scans().size(), std::size_t{2});
    QCOMPARE(w->session().undo_stack()->undoText(), QString("Add mesh sphere.off"));
    w->session().undo_stack()->undo();
    QCOMPARE(w->session().scans().size(), std::size_t{1});
  }

  void noArgumentStartOpensTheSampleScan() {
    const QString png = dir_.path() + "/start.png";
    QProcess app;
    app.start(SKETCH_APP, {"--screenshot", png, "--quit"});
    QVERIFY(app.waitForFinished(120000));
    QCOMPARE(app.exitCode(), 0);
    const QImage shot(png);
    QVERIFY(!shot.isNull());
    // The dragon fills part of the view: many pixels differ from the background's colours.
    int lit = 0;
    for (int y = 0; y < shot.height(); y += 4)
      for (int x = 0; x < shot.width(); x += 4)
        lit += qRed(shot.pixel(x, y)) > 150 ? 1 : 0;
    QVERIFY2(lit > 200, qPrintable(QString("only %1 bright pixels").arg(lit)));
  }

  // Draws on the bundled dragon the way a user would and keeps the picture for the README
  // ("Three pressure strokes on the bundled 202k-triangle dragon, with the placement onto meshes,
  // else the plane. The strokes that leave the scan continue on the drawing plane."), and checks
  // that the strokes and the picture are what it says.
  void drawingOnTheSampleScan() {
    MainWindow w;
    w.resize(1100, 720);
    w.show();
    QSignalSpy opened(&w.files(), &DocumentFiles::opened);
    w.files().new_document({QString(SKETCH_SAMPLE_SCAN)}, {}, true);
    QVERIFY(opened.wait(60000));
    QTest::qWait(100);
    w.set_stroke_style(StrokeStyle::tube);
    QCOMPARE(w.session().settings.placement, Placement::meshes_then_plane);
    const double vw = w.view().camera().viewport_width, vh = w.view().camera().viewport_height;
    const Color colours[] = {{0.95, 0.35, 0.1}, {0.1, 0.6, 0.95}, {0.2, 0.8, 0.3}};
    // Display y of stroke k at u in 0..1 (display y grows upwards).
    auto stroke_y = [vh](int k, double u) {
      return vh * (0.38 + 0.12 * k + 0.05 * std::sin(u * 9 + k));
    };
    for (int k = 0; k < 3; ++k) {
      std::vector<PenSample> samples;
      for (int i = 0; i <= 300; ++i) {
        const double u = i / 300.0;
        PenSample p;
        p.x = vw * (0.28 + 0.45 * u);
        p.y = stroke_y(k, u);
        p.pressure = 0.35 + 0.65 * std::sin(u * M_PI);
        p.time = u * 1.5;
        samples.push_back(p);
      }
      w.session().color = colours[k];
      replay_stroke(w, samples);
    }
    const auto& strokes = w.session().document().strokes;
    QCOMPARE(strokes.size(), std::size_t{3});

    // The strokes: each sample on the dragon where its ray meets the dragon (every triangle
    // tested, no BVH), else on the drawing plane; the three strokes leave the scan somewhere.
    const Scene& scene = w.session().scene();
    QCOMPARE(scene.kind(0), SurfaceKind::mesh);
    QVERIFY(scene.placement(0).is_identity());  // the sample scan sits at the world origin
    const TriangleMesh& dragon = scene.mesh(0);
    QVERIFY(dragon.triangle_count() > 200000);
    const int plane = w.session().active_plane_surface();
    QVERIFY(plane >= 0);
    const DrawingPlane& ground = scene.plane(plane);
    int on_plane = 0;
    for (std::size_t k = 0; k < strokes.size(); ++k) {
      const DrawnStroke& s = strokes[k];
      QCOMPARE(s.color, colours[k]);
      QVERIFY(s.projection.hit_count() > 100);
      for (std::size_t i = 0; i < s.stroke.samples.size(); ++i) {
        const auto& hit = s.projection.points[i];
        on_plane += hit && hit->surface == plane;
        if (i % 15 != 0) continue;
        const QString at = QString("stroke %1 sample %2: ").arg(k).arg(i);
        const RayD ray = s.stroke.camera.ray(s.stroke.samples[i].x, s.stroke.samples[i].y);
        const auto truth = closest_hit_brute_force(dragon, ray.to_float());
        QVERIFY2(hit, qPrintable(at + "not placed"));
        if (truth) {
          QVERIFY2(
              hit->surface == 0 && static_cast<std::uint32_t>(hit->triangle) == truth->triangle,
              qPrintable(at + QString("on surface %1 triangle %2, the ray meets triangle %3")
                                  .arg(hit->surface)
                                  .arg(hit->triangle)
                                  .arg(truth->triangle)));
          QVERIFY2(length(hit->point - ray.at(truth->t)) < 1e-6,
                   qPrintable(at + "not where its ray meets the dragon"));
        } else {
          QVERIFY2(hit->surface == plane, qPrintable(at + "misses the dragon, not on the plane"));
          QVERIFY2(std::abs(dot(hit->point - ground.point, normalize(ground.normal))) < 1e-9,
                   qPrintable(at + "off the drawing plane"));
        }
      }
    }
    QVERIFY2(on_plane > 10, qPrintable(QString("%1 samples continue on the plane").arg(on_plane)));

    w.annotations_panel().select_stroke(std::nullopt);
    QTest::qWait(50);
    w.view().render();
    const QImage view = w.view().grabFramebuffer().convertToFormat(QImage::Format_RGB32);
    QDir().mkpath(SKETCH_ACTUAL_DIR);
    QVERIFY(w.grab().save(QString(SKETCH_ACTUAL_DIR) + "/sketch3d-window.png"));

    // The picture: the same view without the strokes (undone) is the control. The pixels the
    // strokes change take their colours, each stroke along its own path on the screen, and
    // none shows the selection colour.
    QUndoStack* undo = w.session().undo_stack();
    for (int k = 0; k < 3; ++k)
      undo->undo();
    QCOMPARE(w.session().document().strokes.size(), std::size_t{0});
    w.view().render();
    const QImage bare = w.view().grabFramebuffer().convertToFormat(QImage::Format_RGB32);
    QCOMPARE(bare.size(), view.size());
    const double sx = view.width() / vw, sy = view.height() / vh;
    // Which stroke's screen path a pixel is on (within 6 pixels of its samples' display points),
    // or -1; the paths are at least 12 pixels apart.
    auto path_of = [&](int x, int y) {
      const double u = (x / sx / vw - 0.28) / 0.45;
      if (u < -0.02 || u > 1.02) return -1;
      const double display_y = (view.height() - 0.5 - y) / sy;
      for (int k = 0; k < 3; ++k)
        if (std::abs(display_y - stroke_y(k, std::clamp(u, 0.0, 1.0))) < 6) return k;
      return -1;
    };
    // The nearest of the three colours by hue (shading scales the brightness), or -1.
    auto colour_of = [&](const QColor& a) {
      int best = -1;
      double best_d = 0.15;
      const double sum = a.red() + a.green() + a.blue() + 1e-9;
      for (int k = 0; k < 3; ++k) {
        const double csum = colours[k].r + colours[k].g + colours[k].b;
        const double d = std::abs(a.red() / sum - colours[k].r / csum) +
                         std::abs(a.green() / sum - colours[k].g / csum) +
                         std::abs(a.blue() / sum - colours[k].b / csum);
        if (d < best_d) {
          best_d = d;
          best = k;
        }
      }
      return best;
    };
    int on_path[3] = {0, 0, 0}, coloured[3][3] = {}, changed = 0, off_paths = 0, selected = 0,
        dragon_pixels = 0;
    for (int y = 0; y < view.height(); ++y)
      for (int x = 0; x < view.width(); ++x) {
        const QColor a = view.pixelColor(x, y), b = bare.pixelColor(x, y);
        if (b.red() > 150 && std::abs(b.red() - b.blue()) < 60) ++dragon_pixels;  // cream
        const int diff = std::max({std::abs(a.red() - b.red()), std::abs(a.green() - b.green()),
                                   std::abs(a.blue() - b.blue())});
        if (diff <= 48) continue;
        ++changed;
        if (a.red() > 200 && a.green() > 200 && a.blue() < 120) ++selected;
        const int k = path_of(x, y);
        if (k < 0) {
          ++off_paths;
          continue;
        }
        ++on_path[k];
        if (const int c = colour_of(a); c >= 0) ++coloured[k][c];
      }
    QVERIFY2(dragon_pixels > view.width() * view.height() / 20,
             qPrintable(QString("the dragon covers %1 pixels").arg(dragon_pixels)));
    QCOMPARE(selected, 0);
    // Only the strokes changed the picture, each along its own path and in its own colour.
    // (Tubes 2-4 pixels wide: their edge pixels blend with what is behind, so only about
    // two thirds of a stroke's pixels keep its hue.)
    QVERIFY2(off_paths < 0.03 * changed,
             qPrintable(QString("%1 of %2 changed pixels are off the strokes' paths")
                            .arg(off_paths)
                            .arg(changed)));
    for (int k = 0; k < 3; ++k) {
      const QString what = QString("stroke %1: %2 changed pixels on its path, of colours %3 %4 %5")
                               .arg(k)
                               .arg(on_path[k])
                               .arg(coloured[k][0])
                               .arg(coloured[k][1])
                               .arg(coloured[k][2]);
      QVERIFY2(on_path[k] > 400, qPrintable(what));
      QVERIFY2(coloured[k][k] > 0.4 * on_path[k], qPrintable(what));
      for (int j = 0; j < 3; ++j)
        if (j != k) QVERIFY2(coloured[k][j] < 0.05 * coloured[k][k], qPrintable(what));
    }
    for (int k = 0; k < 3; ++k)
      undo->redo();
  }

  /// The sphere moved to UTM-like coordinates, drawn on through the same view moved with it:
  /// the same stroke plus the offset, and the same picture (the mesh's origin is in its actor's
  /// matrix, in double; floats in world coordinates would be a quarter unit off and jitter).
  void drawingOnAGeoreferencedScan() {
    const Vec3d offset{500000, 4000000, 100};
    const QString moved = dir_.path() + "/sphere_utm.off";
    {
      std::ofstream f(moved.toStdString());
      f.precision(17);
      f << "OFF\n" << mesh_->positions.size() << " " << mesh_->triangle_count() << " 0\n";
      for (std::size_t i = 0; i < mesh_->positions.size(); ++i) {
        const Vec3d p = mesh_->world_position(i) + offset;
        f << p.x << " " << p.y << " " << p.z << "\n";
      }
      for (const auto& t : mesh_->triangles)
        f << "3 " << t[0] << " " << t[1] << " " << t[2] << "\n";
    }
    auto draw = [&](const QString& mesh, const Vec3d& shift, QImage& image) {
      MainWindow w;
      w.resize(900, 640);
      w.show();
      QSignalSpy opened(&w.files(), &DocumentFiles::opened);
      w.files().new_document({mesh}, {}, false);
      if (!opened.wait(60000)) qFatal("the mesh did not load");
      w.annotations_panel().hide();
      w.view().setFixedSize(480, 360);
      QTest::qWait(100);
      Camera c = front_camera();
      c.position += shift;
      c.focal_point += shift;
      w.view().camera_controller().apply(c);
      std::vector<PenSample> samples;
      for (int i = 0; i <= 200; ++i) {
        PenSample s;
        s.x = 60 + 1.8 * i;
        s.y = 180 + 60 * std::sin(i / 30.0);
        s.pressure = 0.3 + 0.7 * i / 200;
        s.time = i / 200.0;
        samples.push_back(s);
      }
      replay_stroke(w, samples);
      w.annotations_panel().select_stroke(std::nullopt);
      w.view().render();
      image = w.view().grabFramebuffer();
      return w.session().document().strokes.at(0);
    };
    QImage near_image, far_image;
    const DrawnStroke near = draw(sphere_, {}, near_image);
    const DrawnStroke far = draw(moved, offset, far_image);
    QCOMPARE(far.projection.points.size(), near.projection.points.size());
    int hits = 0, misses = 0;
    for (std::size_t i = 0; i < near.projection.points.size(); ++i) {
      const auto &a = near.projection.points[i], &b = far.projection.points[i];
      QCOMPARE(b.has_value(), a.has_value());
      if (!a) {
        ++misses;
        continue;
      }
      ++hits;
      const double off = length(b->point - offset - a->point);
      QVERIFY2(off < 1e-6, qPrintable(QString("sample %1 is %2 off").arg(i).arg(off)));
    }
    QVERIFY(hits > 100 && misses > 10);  // the stroke crosses the sphere's outline
    QVERIFY(std::abs(far.length() - near.length()) < 1e-6);
    // The stroke is thin (under 1% of the view): count its own colour as well.
    auto stroke_pixels = [](const QImage& image) {
      int n = 0;
      for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x) {
          const QColor c = image.pixelColor(x, y);
          n += c.red() > c.green() + 60 && c.red() > c.blue() + 90 ? 1 : 0;
        }
      return n;
    };
    const int near_stroke = stroke_pixels(near_image), far_stroke = stroke_pixels(far_image);
    QVERIFY2(near_stroke > 150, qPrintable(QString::number(near_stroke)));
    QVERIFY2(
        std::abs(far_stroke - near_stroke) < 0.05 * near_stroke,
        qPrintable(QString("stroke pixels: %1 far, %2 near").arg(far_stroke).arg(near_stroke)));
    const auto d = testing::compare_images(far_image, near_image, 48);
    QVERIFY(d.comparable);
    if (d.changed_fraction > 0.002) {
      QDir().mkpath(SKETCH_ACTUAL_DIR);
      far_image.save(QString(SKETCH_ACTUAL_DIR) + "/georeferenced.png");
      near_image.save(QString(SKETCH_ACTUAL_DIR) + "/georeferenced_expected.png");
      QFAIL(qPrintable(QString("the moved scan looks different: %1% of pixels changed")
                           .arg(d.changed_fraction * 100)));
    }
  }

  /// Pixels of a stroke in the default colour (0.9, 0.35, 0.1), shaded: red well above green and
  /// blue. The cream sphere, the grey background and the selection's yellow do not qualify.
  static int default_colour_pixels(const QImage& image) {
    int n = 0;
    for (int y = 0; y < image.height(); ++y)
      for (int x = 0; x < image.width(); ++x) {
        const QColor c = image.pixelColor(x, y);
        n += c.red() > c.green() + 60 && c.red() > c.blue() + 90 ? 1 : 0;
      }
    return n;
  }

  void renderingMatchesTheBaseline() {
    auto w = open_sphere();
    w->annotations_panel().hide();
    w->view().setFixedSize(480, 360);
    QTest::qWait(100);
    w->view().camera_controller().apply(front_camera());
    std::vector<PenSample> samples;
    for (int i = 0; i <= 200; ++i) {
      PenSample s;
      s.x = 140 + i;
      s.y = 180 + 60 * std::sin(i / 30.0);
      s.pressure = 0.3 + 0.7 * i / 200;
      s.time = i / 200.0;
      samples.push_back(s);
    }
    replay_stroke(*w, samples);
    QCOMPARE(w->session().document().strokes.size(), std::size_t{1});
    // A stroke just drawn is selected: deselect it, so that the picture shows its own colour.
    w->annotations_panel().select_stroke(std::nullopt);
    w->view().render();
    const QImage actual = w->view().grabFramebuffer();
    // The control: the same view with the stroke undone.
    w->session().undo_stack()->undo();
    QCOMPARE(w->session().document().strokes.size(), std::size_t{0});
    w->view().render();
    const QImage control = w->view().grabFramebuffer();

    QDir().mkpath(SKETCH_ACTUAL_DIR);
    const QString baseline = QString(SKETCH_BASELINES) + "/sphere_stroke.png";
    if (qEnvironmentVariableIsSet("SKETCH3D_UPDATE_BASELINES")) actual.save(baseline);
    const QImage expected(baseline);
    const QString out = QString(SKETCH_ACTUAL_DIR) + "/sphere_stroke.png";
    // The stroke is there in its own colour, in the picture and in the baseline alike (the
    // stroke is thin: about 0.3% of the view).
    const int actual_stroke = default_colour_pixels(actual);
    const int expected_stroke = default_colour_pixels(expected);
    const int control_stroke = default_colour_pixels(control);
    const QString counts = QString(
                               "stroke-coloured pixels: %1 drawn, %2 in the baseline, %3 without "
                               "the stroke")
                               .arg(actual_stroke)
                               .arg(expected_stroke)
                               .arg(control_stroke);
    if (expected_stroke < 200 || actual_stroke < 200 ||
        std::abs(actual_stroke - expected_stroke) > 0.1 * expected_stroke || control_stroke > 0) {
      actual.save(out);
      QFAIL(qPrintable(counts + "; actual saved as " + out));
    }
    // Threshold: a pixel changes when a channel moves by more than 48 of 255 (beyond
    // anti-aliasing and rasteriser rounding). At most a quarter of the stroke's own pixels may
    // change (and never more than 1% of the view): a stroke that vanished, moved or changed
    // colour changes all of its pixels; so does a mesh that moved.
    const double pixels = double(actual.width()) * actual.height();
    const double allowed = std::min(0.01 * pixels, 0.25 * expected_stroke);
    const auto d = testing::compare_images(actual, expected, 48);
    if (!d.comparable || d.changed_fraction * pixels > allowed) {
      actual.save(out);
      QFAIL(qPrintable(QString("image differs from %1: %2 pixels changed, %3 allowed; actual "
                               "saved as %4")
                           .arg(baseline)
                           .arg(d.changed_fraction * pixels)
                           .arg(allowed)
                           .arg(out)));
    }
    // The control, without the stroke, must fail the same comparison.
    const auto c = testing::compare_images(control, expected, 48);
    QVERIFY(c.comparable);
    QVERIFY2(c.changed_fraction * pixels > allowed,
             qPrintable(QString("the view without the stroke passes the comparison: %1 pixels "
                                "changed, %2 allowed")
                            .arg(c.changed_fraction * pixels)
                            .arg(allowed)));
  }
};

QTEST_MAIN(AppTest)
#include "app_test.moc"
