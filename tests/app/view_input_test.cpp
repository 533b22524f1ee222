// SPDX-License-Identifier: GPL-3.0-or-later
// The view's pen input and what it shows, driven by real Qt events under a virtual X server:
// ribbons that keep facing the camera, sample times from the events' own timestamps, one saved
// pressure curve for Qt and HID pens, and a live preview whose work per sample is bounded.
#include <QVTKOpenGLNativeWidget.h>
#include <vtkActor.h>
#include <vtkActorCollection.h>
#include <vtkAlgorithm.h>
#include <vtkMapper.h>
#include <vtkPolyData.h>
#include <vtkRenderer.h>
#include <QAction>
#include <QApplication>
#include <QDialog>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFile>
#include <QMouseEvent>
#include <QProcess>
#include <QPushButton>
#include <QSettings>
#include <QSignalSpy>
#include <QTabletEvent>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>

#include <cmath>
#include <fstream>

#include "app_test_support.h"
#include "document_files.h"
#include "main_window.h"
#include "session.h"
#include "sketch/document/document.h"
#include "sketch/strokes/curve.h"
#include "sketch/tablet/hid_descriptor.h"
#include "sketch/tablet/hid_recording.h"
#include "sketch/tablet/pressure_curve.h"
#include "sketch/tablet/report_encoder.h"
#include "stroke_tool.h"
#include "tablet_input.h"

using namespace sketch;
using namespace sketch::gui;
using namespace sketch::tablet;

namespace {

const QString xppen_file = QStringLiteral(SKETCH_HID_DATA) + "/xppen_artist_16_pro_28bd_900a.hid";
constexpr int xppen_pressure_max = 8191;  // tests/data/hid/SOURCES.md: pressure 0..8191

Camera front_camera() {
  Camera c;
  c.position = {0, 0, 6};
  c.focal_point = {0, 0, 0};
  c.view_up = {0, 1, 0};
  c.view_angle = 30;
  return c;
}

QPointF at(SketchView& v, double fx, double fy) {
  return {fx * v.width(), fy * v.height()};
}

void send_mouse(QWidget* w, QEvent::Type type, QPointF pos, Qt::MouseButton button,
                ulong timestamp = 0) {
  const Qt::MouseButtons buttons = type == QEvent::MouseButtonRelease ? Qt::NoButton : button;
  QMouseEvent e(type, pos, w->mapToGlobal(pos.toPoint()), button, buttons, Qt::NoModifier);
  e.setTimestamp(timestamp);
  QApplication::sendEvent(w, &e);
}

void send_tablet(QWidget* w, QEvent::Type type, QPointF pos, double pressure, ulong timestamp) {
  QTabletEvent e(type, pos, w->mapToGlobal(pos.toPoint()), QTabletEvent::Stylus, QTabletEvent::Pen,
                 pressure, 0, 0, 0, 0, 0, Qt::NoModifier, 1,
                 type == QEvent::TabletMove ? Qt::NoButton : Qt::LeftButton,
                 type == QEvent::TabletRelease ? Qt::NoButton : Qt::LeftButton);
  e.setTimestamp(timestamp);
  QApplication::sendEvent(w, &e);
}

/// A Qt pen stroke across the view with pressure k / 8191 for k in `levels`; its samples.
std::vector<PenSample> qt_pen_stroke(MainWindow& w, const std::vector<int>& levels) {
  SketchView& v = w.view();
  const std::size_t before = w.session().document().strokes.size();
  for (std::size_t i = 0; i < levels.size(); ++i) {
    const double u = double(i) / double(levels.size() - 1);
    send_tablet(&v, i == 0 ? QEvent::TabletPress : QEvent::TabletMove, at(v, 0.4 + 0.2 * u, 0.5),
                levels[i] / double(xppen_pressure_max), 1000 + 5 * i);
  }
  send_tablet(&v, QEvent::TabletRelease, at(v, 0.6, 0.5), 0, 1000 + 5 * levels.size());
  const auto& strokes = w.session().document().strokes;
  if (strokes.size() != before + 1) return {};
  return strokes.back().stroke.samples;
}

/// A recording through the XP-Pen's descriptor: hover, then the tip down across the middle of
/// the tablet with raw pressure `levels[i]`, then up.
HidRecording hid_pen_stroke(const std::vector<int>& levels) {
  HidRecording rec = read_hid_recording_file(xppen_file.toStdString());
  rec.events.clear();
  const PenFieldMap map = build_pen_field_map(parse_report_descriptor(rec.descriptor));
  const PenReportLayout& layout = *map.find(7);
  const std::size_t n = levels.size() + 4;
  for (std::size_t i = 0; i < n; ++i) {
    TabletReport r;
    r.report_id = 7;
    r.time = double(i) * 0.004;
    const bool down = i >= 2 && i < 2 + levels.size();
    const double s = std::clamp((double(i) - 2) / double(levels.size() - 1), 0.0, 1.0);
    r.u = 0.42 + 0.16 * s;
    r.v = 0.5;
    r.in_range = true;
    r.tip = down;
    r.pressure = down ? levels[i - 2] / double(xppen_pressure_max) : 0;
    r.raw = quantise(layout, r);
    HidEvent e;
    e.time_us = std::llround(r.time * 1e6);
    e.data = encode_report(map, layout, r);
    rec.events.push_back(std::move(e));
  }
  return rec;
}

std::vector<int> pressure_levels() {
  std::vector<int> levels;
  for (int i = 0; i < 40; ++i)
    levels.push_back(300 + i * 190);
  return levels;
}

QAction* find_action(QWidget& w, const QString& text) {
  for (QAction* a : w.findChildren<QAction*>())
    if (a->text() == text) return a;
  return nullptr;
}

/// The largest |cos| between a ribbon's width direction and the view direction, over every
/// ribbon point pair (vtkRibbonFilter writes two points per line point); a ribbon that faces the
/// camera has its width across the view (0). `ribbons` counts the ribbon actors.
double ribbon_misalignment(SketchView& view, int& ribbons) {
  const Camera cam = view.camera();
  const Vec3d dir = normalize(cam.focal_point - cam.position);
  double worst = 0;
  ribbons = 0;
  vtkActorCollection* actors = view.renderer()->GetActors();
  actors->InitTraversal();
  while (vtkActor* a = actors->GetNextActor()) {
    vtkAlgorithm* source = a->GetMapper() ? a->GetMapper()->GetInputAlgorithm() : nullptr;
    if (!source || !source->IsA("vtkRibbonFilter")) continue;
    ++ribbons;
    source->Update();
    auto* poly = vtkPolyData::SafeDownCast(source->GetOutputDataObject(0));
    for (vtkIdType i = 0; poly && i + 1 < poly->GetNumberOfPoints(); i += 2) {
      double p[3], q[3];
      poly->GetPoint(i, p);
      poly->GetPoint(i + 1, q);
      const Vec3d width{q[0] - p[0], q[1] - p[1], q[2] - p[2]};
      if (length(width) > 0) worst = std::max(worst, std::abs(dot(normalize(width), dir)));
    }
  }
  return worst;
}

double distance_to_polyline(const Vec3d& p, const std::vector<Vec3d>& line) {
  double best = 1e300;
  for (std::size_t i = 0; i + 1 < line.size(); ++i) {
    const Vec3d d = line[i + 1] - line[i];
    const double dd = dot(d, d);
    const double t = dd > 0 ? std::clamp(dot(p - line[i], d) / dd, 0.0, 1.0) : 0.0;
    best = std::min(best, length(p - (line[i] + d * t)));
  }
  return best;
}

}  // namespace

class ViewInputTest : public QObject {
  Q_OBJECT
 private:
  QTemporaryDir dir_;
  QString ball_;

  std::unique_ptr<MainWindow> open_ball() {
    auto w = std::make_unique<MainWindow>();
    w->resize(900, 640);
    w->show();
    QSignalSpy opened(&w->files(), &DocumentFiles::opened);
    w->files().new_document({ball_}, {}, false);
    if (!opened.wait(60000)) qFatal("the mesh did not load");
    QTest::qWait(50);
    w->view().camera_controller().apply(front_camera());
    w->view().render();
    w->session().settings.placement = Placement::meshes;
    return w;
  }

  /// A mouse stroke of `moves` moves across the ball (a wave, so it is not a straight line).
  void draw_with_mouse(MainWindow& w, int moves, double y = 0.5) {
    SketchView& v = w.view();
    send_mouse(&v, QEvent::MouseButtonPress, at(v, 0.38, y), Qt::LeftButton);
    for (int i = 1; i <= moves; ++i) {
      const double u = double(i) / moves;
      send_mouse(&v, QEvent::MouseMove, at(v, 0.38 + 0.24 * u, y - 0.15 * std::sin(u * 5)),
                 Qt::LeftButton);
    }
    send_mouse(&v, QEvent::MouseButtonRelease, at(v, 0.62, y), Qt::LeftButton);
  }

  void check_pressures(const std::vector<PenSample>& samples, const std::vector<int>& levels,
                       const PressureCurve& curve) {
    QCOMPARE(samples.size(), levels.size());
    for (std::size_t i = 0; i < samples.size(); ++i) {
      const double want = curve(levels[i] / double(xppen_pressure_max));
      QVERIFY2(std::abs(samples[i].pressure - want) < 1e-12,
               qPrintable(QString("sample %1: pressure %2, the curve says %3")
                              .arg(i)
                              .arg(samples[i].pressure, 0, 'g', 17)
                              .arg(want, 0, 'g', 17)));
    }
  }

  /// Both pens of `w`: a Qt tablet stroke and a replayed HID stroke with the same pressures.
  void check_both_pens(MainWindow& w, const PressureCurve& curve) {
    const std::vector<int> levels = pressure_levels();
    check_pressures(qt_pen_stroke(w, levels), levels, curve);
    if (QTest::currentTestFailed()) return;
    QSignalSpy done(&w.tablet_input(), &TabletInput::replay_finished);
    QVERIFY(w.tablet_input().replay(hid_pen_stroke(levels), PlaybackSpeed::fast, "curve"));
    QVERIFY(done.wait(60000));
    const auto& strokes = w.session().document().strokes;
    QVERIFY(!strokes.empty());
    check_pressures(strokes.back().stroke.samples, levels, curve);
  }

 private slots:
  void initTestCase() {
    QApplication::setOrganizationName("sketch3d-view-input-test");
    QApplication::setApplicationName("sketch3d-view-input-test");
    QSettings().clear();
    QVERIFY(dir_.isValid());
    ball_ = sketch::testing::write_unit_sphere(dir_.path() + "/ball.off", 40, 80);
  }

  void cleanup() { QSettings().clear(); }

  void ribbonsFaceTheCameraAfterARotation() {
    auto w = open_ball();
    draw_with_mouse(*w, 60);
    QCOMPARE(w->session().document().strokes.size(), std::size_t{1});
    QAction* ribbons_action = find_action(*w, "Strokes as &ribbons");
    QVERIFY(ribbons_action);
    ribbons_action->setChecked(true);
    int ribbons = 0;
    QVERIFY(ribbon_misalignment(w->view(), ribbons) < 1e-3);
    QCOMPARE(ribbons, 1);

    // A real right-drag, diagonally: about 40 degrees of azimuth and of elevation.
    SketchView& v = w->view();
    const Camera before = v.camera();
    send_mouse(&v, QEvent::MouseButtonPress, at(v, 0.3, 0.3), Qt::RightButton);
    for (int i = 1; i <= 10; ++i)
      send_mouse(&v, QEvent::MouseMove, at(v, 0.3, 0.3) + QPointF(10 * i, 10 * i), Qt::RightButton);
    send_mouse(&v, QEvent::MouseButtonRelease, at(v, 0.3, 0.3) + QPointF(100, 100),
               Qt::RightButton);
    QTest::qWait(20);
    const Camera after = v.camera();
    const double turned = dot(normalize(before.focal_point - before.position),
                              normalize(after.focal_point - after.position));
    QVERIFY2(turned < 0.8, qPrintable(QString::number(turned)));
    const double worst = ribbon_misalignment(v, ribbons);
    QCOMPARE(ribbons, 1);
    QVERIFY2(worst < 1e-3,
             qPrintable(QString("the ribbon's width is %1 along the view").arg(worst)));
  }

  void sampleTimesAreTheEventsTimestamps() {
    auto w = open_ball();
    SketchView& v = w->view();
    // Irregular steps, far from the wall clock (the events are sent at once).
    auto stamp = [](int i) { return ulong(4000000000u) + ulong(7 * i + (i % 3) * 4); };
    send_mouse(&v, QEvent::MouseButtonPress, at(v, 0.4, 0.45), Qt::LeftButton, stamp(0));
    for (int i = 1; i <= 30; ++i)
      send_mouse(&v, QEvent::MouseMove, at(v, 0.4 + 0.006 * i, 0.45), Qt::LeftButton, stamp(i));
    send_mouse(&v, QEvent::MouseButtonRelease, at(v, 0.58, 0.45), Qt::LeftButton, stamp(31));
    for (int i = 0; i <= 30; ++i)
      send_tablet(&v, i == 0 ? QEvent::TabletPress : QEvent::TabletMove,
                  at(v, 0.4 + 0.006 * i, 0.55), 0.5, stamp(i) + 123456);
    send_tablet(&v, QEvent::TabletRelease, at(v, 0.58, 0.55), 0, stamp(31) + 123456);

    const auto& strokes = w->session().document().strokes;
    QCOMPARE(strokes.size(), std::size_t{2});
    for (const DrawnStroke& s : strokes) {
      QCOMPARE(s.stroke.samples.size(), std::size_t{31});
      for (int i = 0; i <= 30; ++i) {
        const double want = double(stamp(i) - stamp(0)) / 1000;
        const double got = s.stroke.samples[std::size_t(i)].time;
        QVERIFY2(
            std::abs(got - want) < 1e-12,
            qPrintable(QString("sample %1: %2 s, the event says %3 s").arg(i).arg(got).arg(want)));
      }
    }
  }

  void qtAndHidPensFollowTheSavedCurve() {
    QSettings().setValue("input/pressure_curve", "bezier 0.1 0.7 0.4 1");
    auto w = open_ball();  // loads the curve at start-up
    check_both_pens(*w, PressureCurve::bezier(0.1, 0.7, 0.4, 1));
  }

  void pressureCurveDialogSetsTheCurveAndItSurvivesARestart() {
    auto w = open_ball();
    QAction* action = find_action(*w, "Pressure &curve…");
    QVERIFY(action);
    QString failure = "the dialog did not open";
    QTimer::singleShot(0, [&failure] {
      auto* dialog = qobject_cast<QDialog*>(QApplication::activeModalWidget());
      if (!dialog) return;
      QWidget* editor = dialog->findChild<QWidget*>("pressure_curve_editor");
      auto* x2 = dialog->findChild<QDoubleSpinBox*>("x2");
      auto* y2 = dialog->findChild<QDoubleSpinBox*>("y2");
      auto* buttons = dialog->findChild<QDialogButtonBox*>();
      if (!editor || !x2 || !y2 || !buttons) {
        failure = "no curve editor with the fields x2 and y2 in the dialog";
        dialog->reject();
        return;
      }
      // Drag the first handle with the mouse to (0.25, 0.6); type the second one's numbers.
      auto point = [editor](double x, double y) {
        QPointF p;
        QMetaObject::invokeMethod(editor, "widget_point", Q_RETURN_ARG(QPointF, p),
                                  Q_ARG(double, x), Q_ARG(double, y));
        return p;
      };
      send_mouse(editor, QEvent::MouseButtonPress, point(1.0 / 3, 1.0 / 3), Qt::LeftButton);
      send_mouse(editor, QEvent::MouseMove, point(0.3, 0.5), Qt::LeftButton);
      send_mouse(editor, QEvent::MouseMove, point(0.25, 0.6), Qt::LeftButton);
      send_mouse(editor, QEvent::MouseButtonRelease, point(0.25, 0.6), Qt::LeftButton);
      x2->setValue(0.5);
      y2->setValue(0.95);
      failure.clear();
      buttons->button(QDialogButtonBox::Ok)->click();
    });
    action->trigger();
    QVERIFY2(failure.isEmpty(), qPrintable(failure));
    const PressureCurve curve = PressureCurve::bezier(0.25, 0.6, 0.5, 0.95);
    check_both_pens(*w, curve);
    if (QTest::currentTestFailed()) return;
    QSettings settings;
    QCOMPARE(settings.value("input/pressure_curve").toString(),
             QString("bezier 0.25 0.6 0.5 0.95"));
    w.reset();

    // A new window (an app started again in this process) reads it back.
    auto again = open_ball();
    check_both_pens(*again, curve);
    if (QTest::currentTestFailed()) return;
    again.reset();

    // The real app, started with these settings as its own (a private XDG_CONFIG_HOME).
    settings.sync();
    QTemporaryDir home;
    QVERIFY(QDir().mkpath(home.path() + "/config/sketch3d"));
    QVERIFY(QFile::copy(settings.fileName(), home.path() + "/config/sketch3d/sketch3d.conf"));
    const QString hid = home.path() + "/stroke.hid", doc = home.path() + "/out.sketch.json";
    {
      std::ofstream out(hid.toStdString());
      write_hid_recording(out, hid_pen_stroke(pressure_levels()));
    }
    QProcess app;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert("XDG_CONFIG_HOME", home.path() + "/config");
    env.insert("XDG_DATA_HOME", home.path() + "/data");
    env.insert("SKETCH3D_NO_DIALOGS", "1");
    app.setProcessEnvironment(env);
    app.setProcessChannelMode(QProcess::ForwardedErrorChannel);
    app.start(SKETCH_APP,
              {"--mesh", ball_, "--replay-hid", hid, "--replay-fast", "--save", doc, "--quit"});
    QVERIFY(app.waitForFinished(120000));
    QCOMPARE(app.exitCode(), 0);
    const Document saved = load_document(doc.toStdString());
    QCOMPARE(saved.strokes.size(), std::size_t{1});
    check_pressures(saved.strokes[0].stroke.samples, pressure_levels(), curve);
  }

  void finishedStrokeIsTheFullFitOfItsSamples() {
    auto w = open_ball();
    draw_with_mouse(*w, 600);
    const auto& strokes = w->session().document().strokes;
    QCOMPARE(strokes.size(), std::size_t{1});
    const DrawnStroke& s = strokes[0];
    QVERIFY(s.projection.hit_count() > 500);
    const ProjectedStroke again = project_stroke(w->session().scene(), s.stroke);
    QCOMPARE(again.points.size(), s.projection.points.size());
    for (std::size_t i = 0; i < again.points.size(); ++i)
      QVERIFY(again.points[i] && again.points[i]->point == s.projection.points[i]->point);
    QVERIFY(fit_stroke(s.stroke, again) == s.curve);  // bit for bit
  }

  void livePreviewWorkPerSampleIsBounded() {
    auto w = open_ball();
    SketchView& v = w->view();
    const int moves = 2000;
    send_mouse(&v, QEvent::MouseButtonPress, at(v, 0.38, 0.5), Qt::LeftButton);
    for (int i = 1; i <= moves; ++i) {
      const double u = double(i) / moves;
      send_mouse(&v, QEvent::MouseMove, at(v, 0.38 + 0.24 * u, 0.5 - 0.2 * std::sin(u * 9)),
                 Qt::LeftButton);
    }
    const StrokeTool& tool = w->stroke_tool();
    const PreviewWork work = tool.preview_work();
    // The preview, as the pen is about to lift (world points, before the lift to the eye).
    const std::vector<Vec3d> preview = tool.preview_points();
    send_mouse(&v, QEvent::MouseButtonRelease, at(v, 0.62, 0.5), Qt::LeftButton);
    const auto& strokes = w->session().document().strokes;
    QCOMPARE(strokes.size(), std::size_t{1});
    const std::size_t samples = strokes[0].stroke.samples.size();
    QCOMPARE(samples, std::size_t(moves + 1));
    QVERIFY(strokes[0].projection.hit_count() == samples);  // one piece, all on the ball

    // A fit per sample at most, each of a bounded number of points, however long the stroke.
    QVERIFY2(work.fits <= samples, qPrintable(QString::number(work.fits)));
    QVERIFY2(work.max_points <= 130, qPrintable(QString::number(work.max_points)));
    QVERIFY2(work.points <= 130 * samples, qPrintable(QString::number(work.points)));

    // It still shows the whole stroke, close to the final curve: from its first point to its
    // last, every preview point within a pixel of the curve (each is within the tolerance, half
    // a pixel, of its own smoothed points; they differ near the chunks' ends).
    const DrawnStroke& s = strokes[0];
    QVERIFY(preview.size() > 100);
    QVERIFY(length(preview.front() - s.projection.points.front()->point) < 1e-9);
    QVERIFY(length(preview.back() - s.projection.points.back()->point) < 1e-9);
    std::vector<Vec3d> curve;
    for (const auto& piece : evaluate_curve_geometry(s.curve, 1.0, 64))
      for (const CurvePoint& p : piece)
        curve.push_back(p.position);
    double worst = 0;
    for (const Vec3d& p : preview)
      worst = std::max(worst, distance_to_polyline(p, curve));
    QVERIFY2(worst < s.curve.pixel,
             qPrintable(QString("%1 pixels off the curve").arg(worst / s.curve.pixel)));
  }
};

QTEST_MAIN(ViewInputTest)
#include "view_input_test.moc"
