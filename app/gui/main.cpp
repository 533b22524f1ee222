// SPDX-License-Identifier: GPL-3.0-or-later
// sketch3d [--mesh FILE]... [DOCUMENT.sketch.json]
//   Opens the document (a new one if the file does not exist) with those meshes; Ctrl+S saves
//   to that path. With no arguments, opens the bundled sample scan with a drawing plane.
// Options for demos, measurements and tests:
//   --replay STROKE.csv   draw a stroke file (x,y,pressure,time) into the view once loaded,
//                         then log the per-sample latency
//   --replay-hid IN.hid   play a pen-tablet recording into the view as if drawn, at the
//                         recorded pace (--replay-fast: as fast as possible)
//   --save OUT.sketch.json  save the document to OUT once loaded (after the replays)
//   --screenshot OUT.png  save the view once loaded (after --replay/--replay-hid)
//   --quit                quit after the above
//   --recover             restore the newest autosave a crashed session left (of the document
//                         given, else of any) without asking
// Runs with --quit, --screenshot, --save, --replay or --replay-hid are scripted: they never
// wait on a dialog (recovery files are only reported on stderr, errors and mesh warnings go
// there too). When the document or a mesh cannot be loaded, a scripted run does none of the
// above and, with --quit, exits with status 1.
// SKETCH3D_AUTOSAVE_MS sets the autosave interval (else the setting autosave/interval_ms).
#include <QVTKOpenGLNativeWidget.h>
#include <QApplication>
#include <QCommandLineParser>
#include <QDir>
#include <QFileInfo>
#include <QSurfaceFormat>
#include <QTimer>

#include <cstdio>
#include <memory>

#include "document_files.h"
#include "main_window.h"
#include "replay.h"
#include "session.h"
#include "tablet_input.h"

namespace {

QString sample_scan() {
  const QString env = qEnvironmentVariable("SKETCH3D_RESOURCES");
  const QStringList roots = {env, QCoreApplication::applicationDirPath() + "/../share/sketch3d",
                             QStringLiteral(SKETCH_SOURCE_RESOURCES)};
  for (const QString& root : roots) {
    const QString path = root + "/sample/dragon.ply";
    if (!root.isEmpty() && QFileInfo::exists(path)) return path;
  }
  return {};
}

}  // namespace

int main(int argc, char** argv) {
  QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());
  QApplication app(argc, argv);
  QApplication::setApplicationName("sketch3d");
  QApplication::setOrganizationName("sketch3d");

  QCommandLineParser parser;
  parser.setApplicationDescription("Draw in 3D on planes and on scanned meshes.");
  parser.addHelpOption();
  QCommandLineOption mesh("mesh", "Open a mesh (PLY, OBJ, STL, VTP, VTK, OFF).", "FILE");
  QCommandLineOption replay("replay", "Draw a stroke file (x,y,pressure,time).", "STROKE.csv");
  QCommandLineOption replay_hid("replay-hid", "Play a pen-tablet recording (hid-recorder format).",
                                "IN.hid");
  QCommandLineOption replay_fast("replay-fast", "Play --replay-hid as fast as possible.");
  QCommandLineOption shot("screenshot", "Save a PNG of the view once loaded.", "OUT.png");
  QCommandLineOption save("save", "Save the document to OUT once loaded (after the replays).",
                          "OUT.sketch.json");
  QCommandLineOption quit("quit", "Quit after --replay/--save/--screenshot.");
  QCommandLineOption recover("recover",
                             "Restore the newest autosave left by a crashed session (of the "
                             "document given, else of any) without asking.");
  parser.addOptions({mesh, replay, replay_hid, replay_fast, save, shot, quit, recover});
  parser.addPositionalArgument("document", "A .sketch.json document (created if missing).");
  parser.process(app);

  const bool scripted = parser.isSet(replay) || parser.isSet(replay_hid) || parser.isSet(shot) ||
                        parser.isSet(save) || parser.isSet(quit);
  sketch::gui::MainWindow window;
  window.files().set_scripted(scripted);
  window.show();
  const QStringList meshes = parser.values(mesh);
  const QStringList docs = parser.positionalArguments();
  auto open_asked = [&window, meshes, docs] {
    if (!docs.isEmpty() && QFileInfo::exists(docs[0])) {
      window.files().open(docs[0], meshes);
    } else if (!docs.isEmpty() || !meshes.isEmpty()) {
      window.files().new_document(meshes, docs.value(0), meshes.isEmpty());
    } else {
      const QString sample = sample_scan();
      if (sample.isEmpty())
        std::fprintf(stderr, "sketch3d: the bundled sample scan was not found\n");
      window.files().new_document(sample.isEmpty() ? QStringList{} : QStringList{sample}, {}, true);
    }
  };
  // A scripted run whose document or mesh cannot be loaded stops there (the error is on stderr
  // already, from DocumentFiles). Connected before anything is opened: a document that cannot
  // be read fails at once, before the opened() that would never come.
  auto failed = std::make_shared<bool>(false);
  if (scripted)
    QObject::connect(&window.files(), &sketch::gui::DocumentFiles::load_failed, &window,
                     [failed, quit_after = parser.isSet(quit)] {
                       if (*failed) return;
                       *failed = true;
                       std::fprintf(stderr, "sketch3d: the load failed; nothing else is done\n");
                       if (quit_after) QTimer::singleShot(0, [] { QApplication::exit(1); });
                     });
  // Recovery first: a restored autosave takes the place of what was asked for.
  using Mode = sketch::gui::DocumentFiles::RecoveryMode;
  const Mode mode = parser.isSet(recover)                 ? Mode::restore
                    : docs.isEmpty() && !meshes.isEmpty() ? Mode::report
                                                          : Mode::ask;
  QObject::connect(&window.files(), &sketch::gui::DocumentFiles::recovery_failed, &window,
                   open_asked, Qt::QueuedConnection);
  if (!window.files().offer_recovery(docs.value(0), mode)) open_asked();

  if (scripted) {
    const QString stroke = parser.value(replay), hid = parser.value(replay_hid),
                  png = parser.value(shot), out = parser.value(save);
    const bool quit_after = parser.isSet(quit);
    const auto speed = parser.isSet(replay_fast) ? sketch::gui::PlaybackSpeed::fast
                                                 : sketch::gui::PlaybackSpeed::realtime;
    auto finish = [&window, png, out, quit_after](int status) {
      if (!out.isEmpty() && !window.files().save_to(out)) {
        std::fprintf(stderr, "sketch3d: cannot save %s\n", qPrintable(out));
        status = 1;
      }
      if (!png.isEmpty() && !window.save_screenshot(png)) {
        std::fprintf(stderr, "sketch3d: cannot write %s\n", qPrintable(png));
        status = 1;
      }
      if (quit_after) QTimer::singleShot(0, [status] { QApplication::exit(status); });
    };
    QObject::connect(
        &window.files(), &sketch::gui::DocumentFiles::opened, &window,
        [&window, stroke, hid, speed, finish, failed] {
          if (*failed) return;
          int status = 0;
          if (!stroke.isEmpty() && !sketch::gui::replay_stroke_file(window, stroke)) status = 1;
          if (hid.isEmpty()) return finish(status);
          sketch::gui::TabletInput& input = window.tablet_input();
          QObject::connect(&input, &sketch::gui::TabletInput::replay_finished, &window,
                           [finish, status] { finish(status); });
          if (!input.replay_file(hid, speed)) {
            std::fprintf(stderr, "sketch3d: %s\n", qPrintable(input.last_error()));
            finish(1);
          }
        },
        Qt::QueuedConnection);
  }
  return QApplication::exec();
}
