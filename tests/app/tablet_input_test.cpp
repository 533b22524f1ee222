// SPDX-License-Identifier: GPL-3.0-or-later
// Pen tablets in the app (docs/tablet.md, "In the app"): .hid recordings replayed into a real
// window, a live device read on the session's thread, "Record input", an unplugged device, the
// Input menu and its messages. Runs under a virtual X server.
#include <QVTKOpenGLNativeWidget.h>
#include <unistd.h>
#include <QAction>
#include <QApplication>
#include <QElapsedTimer>
#include <QFile>
#include <QMenuBar>
#include <QProcess>
#include <QSettings>
#include <QSignalSpy>
#include <QStatusBar>
#include <QTabletEvent>
#include <QTemporaryDir>
#include <QTest>
#include <QThread>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <fstream>

#include "app_test_support.h"
#include "document_files.h"
#include "main_window.h"
#include "recording_device.h"
#include "session.h"
#include "sketch/bvh/mesh_bvh.h"
#include "sketch/document/document.h"
#include "sketch/mesh/off_file.h"
#include "sketch/tablet/area_mapping.h"
#include "sketch/tablet/hid_descriptor.h"
#include "sketch/tablet/report_decoder.h"
#include "sketch/tablet/report_encoder.h"
#include "tablet_input.h"
#include "tablet_input_access.h"

using namespace sketch;
using namespace sketch::gui;
using namespace sketch::tablet;
using sketch::test::RecordingDevice;

namespace {

constexpr double line_v = 0.4;
const QString hid_data = QStringLiteral(SKETCH_HID_DATA);
// tests/data/hid/SOURCES.md: the Artist 16 Pro's pen reports are ID 7; the pen is down in events
// 2092..2550 and 2656..3091 (near the middle of the tablet), up and in range around them.
const QString xppen_file = hid_data + "/xppen_artist_16_pro_28bd_900a.hid";

/// A UV sphere of radius 1 at the origin, as OFF.
QString write_ball(const QString& dir) {
  return sketch::testing::write_unit_sphere(dir + "/ball.off", 40, 80);
}

/// Events [first, last) of a recording, same header.
HidRecording slice(const HidRecording& rec, std::size_t first, std::size_t last) {
  HidRecording out = rec;
  out.events.assign(rec.events.begin() + std::ptrdiff_t(first),
                    rec.events.begin() + std::ptrdiff_t(last));
  return out;
}

/// Reads nothing until opened, then plays its recording (tests start recording first).
class GatedDevice : public TabletDevice {
 public:
  GatedDevice(HidRecording rec, RecordingDevice::AtEnd at_end, std::atomic<bool>& open)
      : inner_(std::move(rec), at_end), open_(open) {}
  TabletDeviceInfo info() const override { return inner_.info(); }
  std::vector<std::uint8_t> report_descriptor() override { return inner_.report_descriptor(); }
  std::size_t read_report(std::span<std::uint8_t> buffer, int timeout_ms) override {
    if (!open_) {
      QThread::msleep(std::min(timeout_ms, 5));
      return 0;
    }
    return inner_.read_report(buffer, timeout_ms);
  }
  std::size_t delivered() const { return inner_.delivered(); }

 private:
  RecordingDevice inner_;
  std::atomic<bool>& open_;
};

Camera front_camera() {
  Camera c;
  c.position = {0, 0, 6};
  c.focal_point = {0, 0, 0};
  c.view_up = {0, 1, 0};
  c.view_angle = 30;
  return c;
}

/// The pen states of a synthetic stroke: hover in, tip down along v = line_v from u0 to u1, tip
/// up, hover out. `eraser` uses the eraser end.
std::vector<TabletReport> line_path(double u0, double u1, int down, bool eraser) {
  std::vector<TabletReport> path;
  const int n = down + 10;
  for (int i = 0; i < n; ++i) {
    TabletReport r;
    r.report_id = 7;
    r.time = i * 0.004;
    const double s = std::clamp((i - 5) / double(down - 1), 0.0, 1.0);
    r.u = u0 + (u1 - u0) * s;
    r.v = line_v;
    r.in_range = true;
    r.tip = i >= 5 && i < 5 + down;
    r.pressure = r.tip ? 0.25 + 0.5 * s : 0;
    r.eraser = eraser;
    path.push_back(r);
  }
  return path;
}

/// A recording of `path` through the XP-Pen's descriptor, made with libsketch's encoder.
HidRecording encode_path(const HidRecording& header, const std::vector<TabletReport>& path) {
  HidRecording rec = header;
  rec.events.clear();
  const PenFieldMap map = build_pen_field_map(parse_report_descriptor(rec.descriptor));
  const PenReportLayout& layout = *map.find(7);
  for (TabletReport r : path) {
    r.raw = quantise(layout, r);
    HidEvent e;
    e.time_us = std::llround(r.time * 1e6);
    e.data = encode_report(map, layout, r);
    rec.events.push_back(std::move(e));
  }
  return rec;
}

QAction* find_action(QWidget& w, const QString& text) {
  for (QAction* a : w.findChildren<QAction*>())
    if (a->text() == text) return a;
  return nullptr;
}

}  // namespace

class TabletInputTest : public QObject {
  Q_OBJECT
 private:
  QTemporaryDir dir_;
  QString ball_;
  std::unique_ptr<TriangleMesh> mesh_;
  HidRecording xppen_;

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
    w->session().settings.placement = Placement::meshes;  // every point on the ball, or a miss
    return w;
  }

  /// The view samples a recording should give, computed with libsketch directly: decode,
  /// letterbox the tablet onto the viewport, apply the app's pressure curve. One list per
  /// stroke (tip down and in range).
  std::vector<std::vector<PenSample>> expected_strokes(const HidRecording& rec,
                                                       const SketchView& view) {
    const ReportDecoder decoder(build_pen_field_map(parse_report_descriptor(rec.descriptor)));
    const Camera cam = view.camera();
    std::vector<std::vector<PenSample>> strokes;
    bool down = false;
    double t0 = 0;
    const std::int64_t first_us = rec.events.front().time_us;
    for (const HidEvent& e : rec.events) {
      const auto r = decoder.decode(e.data, double(e.time_us - first_us) * 1e-6);
      if (!r) continue;
      const bool now_down = r->tip && r->in_range;
      if (now_down && !down) {
        strokes.emplace_back();
        t0 = r->time;
      }
      down = now_down;
      if (!down) continue;
      AreaMappingSettings s;
      s.target = {0, 0, cam.viewport_width, cam.viewport_height};
      s.tablet_aspect = tablet_aspect(*decoder.map().find(r->report_id));
      const AreaMapping mapping(s);
      PenSample p;
      mapping.map(r->u, r->v, p.x, p.y);
      p.pressure = view.pressure_curve()(r->pressure);
      p.time = r->time - t0;
      strokes.back().push_back(p);
    }
    return strokes;
  }

  void check_samples(const std::vector<PenSample>& got, const std::vector<PenSample>& want) {
    QCOMPARE(got.size(), want.size());
    for (std::size_t i = 0; i < got.size(); ++i) {
      QVERIFY2(std::abs(got[i].x - want[i].x) < 1e-9, qPrintable(QString::number(i)));
      QVERIFY(std::abs(got[i].y - want[i].y) < 1e-9);
      QVERIFY(std::abs(got[i].pressure - want[i].pressure) < 1e-9);
      QVERIFY(std::abs(got[i].time - want[i].time) < 1e-9);
    }
  }

  /// Every placed point is the closest hit of its sample's ray (every triangle tested) and
  /// lies on the unit ball.
  void check_on_mesh(const DrawnStroke& s, int at_least) {
    const QString wrong = sketch::testing::stroke_off_mesh(*mesh_, s, at_least, 5e-3);
    QVERIFY2(wrong.isEmpty(), qPrintable(wrong));
  }

 private slots:
  void initTestCase() {
    QApplication::setOrganizationName("sketch3d-tablet-input-test");
    QApplication::setApplicationName("sketch3d-tablet-input-test");
    QSettings().clear();
    QVERIFY(dir_.isValid());
    ball_ = write_ball(dir_.path());
    mesh_ = std::make_unique<TriangleMesh>(read_off_file(ball_.toStdString()));
    xppen_ = read_hid_recording_file(xppen_file.toStdString());
    QCOMPARE(xppen_.events.size(), std::size_t{16081});
  }

  void replayedRecordingDrawsWhereTheMappingSays() {
    auto w = open_ball();
    w->view().set_pressure_curve(PressureCurve::gamma(0.7));
    const HidRecording part = slice(xppen_, 2000, 3100);
    TabletInput& input = w->tablet_input();
    QSignalSpy done(&input, &TabletInput::replay_finished);
    QSignalSpy hovered(&w->view(), &SketchView::hovered);
    QVERIFY(input.replay(part, PlaybackSpeed::fast, "xppen"));
    QVERIFY(done.wait(120000));
    QVERIFY(!input.replaying());

    const auto want = expected_strokes(part, w->view());
    QCOMPARE(want.size(), std::size_t{2});
    QCOMPARE(want[0].size(), std::size_t{2550 - 2092 + 1});
    const auto& strokes = w->session().document().strokes;
    QCOMPARE(strokes.size(), want.size());
    for (std::size_t k = 0; k < strokes.size(); ++k) {
      check_samples(strokes[k].stroke.samples, want[k]);
      check_on_mesh(strokes[k], 100);
    }
    QVERIFY(hovered.count() > 1000);  // every in-range report hovers
    QCOMPARE(w->session().undo_stack()->count(), 2);
  }

  void syntheticLineLandsOnTheLetterboxedViewport() {
    auto w = open_ball();
    const HidRecording rec = encode_path(xppen_, line_path(0.42, 0.58, 60, false));
    QSignalSpy done(&w->tablet_input(), &TabletInput::replay_finished);
    QVERIFY(w->tablet_input().replay(rec, PlaybackSpeed::fast, "line"));
    QVERIFY(done.wait(60000));
    const auto& strokes = w->session().document().strokes;
    QCOMPARE(strokes.size(), std::size_t{1});
    const auto& samples = strokes[0].stroke.samples;
    QCOMPARE(samples.size(), std::size_t{60});
    // The tablet (13551 x 7662) is wider than the view: it spans the view's width and is centred
    // vertically (letterbox), so x = u * width and y = height / 2 + (0.5 - v) * width / aspect.
    const Camera cam = w->view().camera();
    const double aspect = 13551.0 / 7662.0;
    QVERIFY(cam.viewport_width / cam.viewport_height < aspect);
    const double y = cam.viewport_height / 2 + (0.5 - line_v) * cam.viewport_width / aspect;
    for (std::size_t i = 0; i < samples.size(); ++i) {
      const double u = 0.42 + 0.16 * double(i) / 59;
      QVERIFY(std::abs(samples[i].x - u * cam.viewport_width) < 0.05);
      QVERIFY(std::abs(samples[i].y - y) < 0.05);
      QVERIFY(std::abs(samples[i].pressure - (0.25 + 0.5 * double(i) / 59)) < 1e-3);
    }
    check_samples(samples, expected_strokes(rec, w->view())[0]);
    check_on_mesh(strokes[0], 60);

    // The eraser end over the stroke erases it, as the Qt eraser does.
    const HidRecording erase = encode_path(xppen_, line_path(0.45, 0.55, 20, true));
    QVERIFY(w->tablet_input().replay(erase, PlaybackSpeed::fast, "eraser"));
    QVERIFY(done.wait(60000));
    QCOMPARE(w->session().document().strokes.size(), std::size_t{0});
  }

  void realtimeReplayKeepsTheRecordedPace() {
    auto w = open_ball();
    const HidRecording part = slice(xppen_, 1030, 1130);
    const double span = double(part.events.back().time_us - part.events.front().time_us) * 1e-6;
    QVERIFY(span > 0.3);
    QSignalSpy done(&w->tablet_input(), &TabletInput::replay_finished);
    QElapsedTimer clock;
    clock.start();
    QVERIFY(w->tablet_input().replay(part, PlaybackSpeed::realtime, "pace"));
    QVERIFY(done.wait(60000));
    const double took = clock.nsecsElapsed() * 1e-9;
    QVERIFY2(took >= span - 0.01, qPrintable(QString("%1 s for %2 s").arg(took).arg(span)));
    // The recording ends with the pen down: the stroke is finished, and its times are the file's.
    const auto& strokes = w->session().document().strokes;
    QCOMPARE(strokes.size(), std::size_t{1});
    check_samples(strokes[0].stroke.samples, expected_strokes(part, w->view())[0]);
  }

  void liveDeviceDrawsAndRecordsIdenticalReports() {
    auto w = open_ball();
    TabletInput& input = w->tablet_input();
    QString why;
    QVERIFY(!input.can_record(&why));
    QVERIFY(why.contains("Raw HID"));
    QAction* record = find_action(*w, "&Record input…");
    QVERIFY(record);
    QVERIFY(!record->isEnabled());
    QVERIFY(!record->toolTip().isEmpty());

    const HidRecording part = slice(xppen_, 2000, 2600);
    std::atomic<bool> open{false};
    auto device = std::make_unique<GatedDevice>(part, RecordingDevice::AtEnd::idle, open);
    const GatedDevice* fake = device.get();
    QVERIFY(input.use_device(std::move(device), "fake XP-Pen"));
    QCOMPARE(input.source(), InputSource::hid_device);
    QVERIFY(record->isEnabled());
    const QString path = dir_.path() + "/recorded.hid";
    QVERIFY(input.start_recording(path));
    QVERIFY(input.recording());
    QCOMPARE(find_action(*w, "Stop &recording"), record);

    // Qt's tablet events do not draw while the raw device is the pen.
    QTabletEvent press(QEvent::TabletPress, QPointF(400, 300), QPointF(400, 300),
                       QTabletEvent::Stylus, QTabletEvent::Pen, 0.5, 0, 0, 0, 0, 0, Qt::NoModifier,
                       1, Qt::LeftButton, Qt::LeftButton);
    QApplication::sendEvent(&w->view(), &press);
    QVERIFY(!w->view().drawing());

    open = true;
    const auto& strokes = w->session().document().strokes;
    QTRY_COMPARE_WITH_TIMEOUT(strokes.size(), std::size_t{1}, 60000);
    QTRY_COMPARE_WITH_TIMEOUT(fake->delivered(), part.events.size(), 60000);
    QTRY_COMPARE_WITH_TIMEOUT(input.recorded_reports(), part.events.size(), 60000);
    QVERIFY(!QFile::exists(path));  // written on stop, not before
    QVERIFY(input.stop_recording());
    QVERIFY(QFile::exists(path));
    QVERIFY(!QFile::exists(path + ".partial-" + QString::number(::getpid())));

    // The stroke: where the mapping says (times are the session's clock, so not compared).
    const auto want = expected_strokes(part, w->view());
    QCOMPARE(want.size(), std::size_t{1});
    const auto& got = strokes[0].stroke.samples;
    QCOMPARE(got.size(), want[0].size());
    for (std::size_t i = 0; i < got.size(); ++i) {
      QVERIFY(std::abs(got[i].x - want[0][i].x) < 1e-9);
      QVERIFY(std::abs(got[i].y - want[0][i].y) < 1e-9);
    }
    check_on_mesh(strokes[0], 100);

    // The recording: the same reports, descriptor, name and ids.
    const HidRecording back = read_hid_recording_file(path.toStdString());
    QCOMPARE(back.descriptor, part.descriptor);
    QCOMPARE(back.name, part.name);
    QCOMPARE(back.vendor_id, part.vendor_id);
    QCOMPARE(back.product_id, part.product_id);
    QCOMPARE(back.events.size(), part.events.size());
    for (std::size_t i = 0; i < back.events.size(); ++i)
      QCOMPARE(back.events[i].data, part.events[i].data);
    for (std::size_t i = 1; i < back.events.size(); ++i)
      QVERIFY(back.events[i].time_us >= back.events[i - 1].time_us);

    // ... and replays back to the same strokes.
    QSignalSpy done(&input, &TabletInput::replay_finished);
    QVERIFY(input.replay_file(path, PlaybackSpeed::fast));
    QVERIFY(done.wait(60000));
    QCOMPARE(strokes.size(), std::size_t{2});
    QCOMPARE(strokes[1].stroke.samples.size(), want[0].size());

    input.use_qt_events();
    QCOMPARE(input.source(), InputSource::qt_tablet);
    QCOMPARE(QSettings().value("input/source").toString(), QString("qt"));
  }

  void unpluggedDeviceMidStrokeFinishesTheStroke() {
    auto w = open_ball();
    TabletInput& input = w->tablet_input();
    // The pen goes down at event 2092 and is still down when the device goes away at 2300.
    const HidRecording part = slice(xppen_, 2000, 2300);
    std::atomic<bool> open{false};
    QVERIFY(input.use_device(
        std::make_unique<GatedDevice>(part, RecordingDevice::AtEnd::unplug, open), "fake tablet"));
    const QString path = dir_.path() + "/unplugged.hid";
    QVERIFY(input.start_recording(path));
    QSignalSpy lost(&input, &TabletInput::device_lost);
    open = true;
    QVERIFY(lost.wait(60000));

    const auto& strokes = w->session().document().strokes;
    QCOMPARE(strokes.size(), std::size_t{1});
    QCOMPARE(strokes[0].stroke.samples.size(), std::size_t{2300 - 2092});
    check_on_mesh(strokes[0], 100);
    QVERIFY(!w->view().drawing());
    QCOMPARE(input.source(), InputSource::qt_tablet);
    QVERIFY(!input.recording());
    const QString shown = w->statusBar()->currentMessage();
    QVERIFY2(shown.contains("disconnected") && shown.contains("kept"), qPrintable(shown));
    QCOMPARE(read_hid_recording_file(path.toStdString()).events.size(), part.events.size());
    // One undo step for the stroke, as for a pen lifted normally.
    QCOMPARE(w->session().undo_stack()->count(), 1);
  }

  void persistedDeviceThatIsGoneFallsBackToQtEvents() {
    {
      QSettings s;
      s.setValue("input/source", "hid");
      s.setValue("input/hid_path", "/dev/hidraw-not-there");
      s.setValue("input/hid_vendor", 0x28bd);
      s.setValue("input/hid_product", 0x900a);
      s.setValue("input/hid_name", "Gone Tablet");
    }
    MainWindow w;
    w.show();
    QCOMPARE(w.tablet_input().source(), InputSource::qt_tablet);
    QVERIFY(w.tablet_input().last_error().contains("Gone Tablet"));
    QVERIFY(w.tablet_input().last_error().contains("not connected"));
    QSettings().clear();
  }

  void messagesSayWhatToDo() {
    QTemporaryDir dev;
    QVERIFY(hid_devices_problem({}, {}, dev.path()).contains("no /dev/hidraw"));
    QFile node(dev.path() + "/hidraw0");
    QVERIFY(node.open(QIODevice::WriteOnly));
    node.close();
    QVERIFY(hid_devices_problem({}, {}, dev.path()).contains("No pen tablet found"));
    TabletDeviceInfo d;
    d.path = (dev.path() + "/hidraw0").toStdString();
    d.vendor_id = 0x256c;
    d.product_id = 0x006d;
    d.manufacturer = "HUION";
    d.product = "Huion Tablet";
    QVERIFY(hid_device_label(d).contains("HUION Huion Tablet — 256c:006d — "));
    if (::geteuid() != 0) {  // root may open anything
      node.setPermissions({});
      const QString text = hid_devices_problem({}, {}, dev.path());
      QVERIFY2(text.contains("udev") && text.contains("plugdev") && text.contains("input"),
               qPrintable(text));
      const QString one = hid_devices_problem({d}, {}, dev.path());
      QVERIFY(one.contains("256c"));
      QVERIFY(hid_device_label(d).contains("no permission"));
    }
    QVERIFY(hid_devices_problem({}, "hidapi failed", dev.path()).contains("hidapi failed"));
  }

  /// Runs the app on the ball with `extra` arguments, a screenshot and --quit; returns the
  /// screenshot.
  QImage run_app_on_ball(const QStringList& extra, const QString& png) {
    QProcess app;
    app.setProcessChannelMode(QProcess::ForwardedErrorChannel);
    app.start(SKETCH_APP,
              QStringList{"--mesh", ball_} + extra + QStringList{"--screenshot", png, "--quit"});
    if (!app.waitForFinished(120000)) return {};
    if (app.exitStatus() != QProcess::NormalExit || app.exitCode() != 0) return {};
    return QImage(png).convertToFormat(QImage::Format_RGB32);
  }

  void commandLineReplaysIntoTheView() {
    const double u0 = 0.4, u1 = 0.6;
    const int down = 80;
    const HidRecording rec = encode_path(xppen_, line_path(u0, u1, down, false));
    const QString hid = dir_.path() + "/line.hid";
    {
      std::ofstream out(hid.toStdString());
      write_hid_recording(out, rec);
    }
    const QString doc = dir_.path() + "/replayed.sketch.json";
    const QImage shot = run_app_on_ball({"--replay-hid", hid, "--replay-fast", "--save", doc},
                                        dir_.path() + "/replayed.png");
    QVERIFY(!shot.isNull());
    // The control: the same start, nothing replayed.
    const QImage bare = run_app_on_ball({}, dir_.path() + "/bare.png");
    QVERIFY(!bare.isNull());
    QCOMPARE(bare.size(), shot.size());

    // The document the run saved holds the stroke: one sample per report with the tip down,
    // where the letterboxed mapping puts it (the tablet, 13551 x 7662, is wider than the view:
    // x = u * width, y = height / 2 + (0.5 - v) * width / aspect), every point on the ball.
    const Document saved = load_document(doc.toStdString());
    QCOMPARE(saved.strokes.size(), std::size_t{1});
    const DrawnStroke& stroke = saved.strokes[0];
    const auto& samples = stroke.stroke.samples;
    QCOMPARE(samples.size(), std::size_t(down));
    const double vw = stroke.stroke.camera.viewport_width,
                 vh = stroke.stroke.camera.viewport_height;
    const double aspect = 13551.0 / 7662.0;
    QVERIFY(vw / vh < aspect);
    const double line_y = vh / 2 + (0.5 - line_v) * vw / aspect;
    for (std::size_t i = 0; i < samples.size(); ++i) {
      const double u = u0 + (u1 - u0) * double(i) / (down - 1);
      QVERIFY2(std::abs(samples[i].x - u * vw) < 0.05, qPrintable(QString::number(i)));
      QVERIFY2(std::abs(samples[i].y - line_y) < 0.05, qPrintable(QString::number(i)));
    }
    check_on_mesh(stroke, down);

    // The screenshot shows it: the pixels that differ from the control are along that line
    // (image rows run downwards), and they run from one end of it to the other.
    QCOMPARE(shot.width(), int(vw));
    QCOMPARE(shot.height(), int(vh));
    const int row = int(std::lround(vh - line_y));
    int changed = 0, on_line = 0, near_start = 0, near_end = 0;
    for (int y = 0; y < shot.height(); ++y)
      for (int x = 0; x < shot.width(); ++x) {
        const QRgb a = shot.pixel(x, y), b = bare.pixel(x, y);
        const int diff = std::max({std::abs(qRed(a) - qRed(b)), std::abs(qGreen(a) - qGreen(b)),
                                   std::abs(qBlue(a) - qBlue(b))});
        if (diff <= 48) continue;
        ++changed;
        if (std::abs(y - row) > 6 || x < u0 * vw - 6 || x > u1 * vw + 6) continue;
        ++on_line;
        near_start += x < (u0 + 0.02) * vw;
        near_end += x > (u1 - 0.02) * vw;
      }
    const QString counts = QString(
                               "%1 changed pixels, %2 on the stroke's line (%3 near its start, "
                               "%4 near its end)")
                               .arg(changed)
                               .arg(on_line)
                               .arg(near_start)
                               .arg(near_end);
    QVERIFY2(on_line > 0.1 * vw, qPrintable(counts));
    QVERIFY2(on_line > 0.97 * changed, qPrintable(counts));
    QVERIFY2(near_start > 0 && near_end > 0, qPrintable(counts));

    QProcess bad;
    bad.start(SKETCH_APP, {"--mesh", ball_, "--replay-hid", dir_.path() + "/none.hid", "--quit"});
    QVERIFY(bad.waitForFinished(120000));
    QCOMPARE(bad.exitCode(), 1);
  }
};

QTEST_MAIN(TabletInputTest)
#include "tablet_input_test.moc"
