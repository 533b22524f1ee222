// SPDX-License-Identifier: GPL-3.0-or-later
// Loading meshes and documents in the app as a user meets it: Cancel stops a load midway, load
// errors say what is wrong, the busy bar goes away, warnings are shown, scripted runs end.
#include <QVTKOpenGLNativeWidget.h>
#include <QApplication>
#include <QDir>
#include <QElapsedTimer>
#include <QFileInfo>
#include <QImage>
#include <QMessageBox>
#include <QProcess>
#include <QProgressBar>
#include <QPushButton>
#include <QSignalSpy>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>

#include <filesystem>
#include <memory>

#include "../unit/grid_mesh_files.h"
#include "app_test_support.h"
#include "document_files.h"
#include "main_window.h"
#include "scan_jobs.h"
#include "session.h"
#include "sketch/document/document.h"

using namespace sketch;
using namespace sketch::gui;

namespace {

QPushButton* cancel_button(MainWindow& w) {
  for (QPushButton* b : w.statusBar()->findChildren<QPushButton*>())
    if (b->text() == QObject::tr("Cancel")) return b;
  return nullptr;
}

QProgressBar* busy_bar(MainWindow& w) {
  return w.statusBar()->findChild<QProgressBar*>();
}

/// Everything DocumentFiles said (status bar messages), joined by newlines.
QString said(const QSignalSpy& spy) {
  QStringList all;
  for (const QList<QVariant>& args : spy)
    all << args.value(0).toString();
  return all.join('\n');
}

struct Run {
  bool finished = false;
  int status = -1;
  QString err;
};

/// Runs the app with `args`; a run still going after `timeout_ms` is killed (finished false).
Run run_app(const QStringList& args, int timeout_ms = 60000) {
  QProcess app;
  app.start(SKETCH_APP, args);
  Run r;
  r.finished = app.waitForFinished(timeout_ms);
  if (!r.finished) {
    app.kill();
    app.waitForFinished();
  }
  r.status = app.exitStatus() == QProcess::NormalExit ? app.exitCode() : -1;
  r.err = QString::fromLocal8Bit(app.readAllStandardError());
  return r;
}

}  // namespace

class LoadingTest : public QObject {
  Q_OBJECT
 private:
  QTemporaryDir dir_;
  QString sphere_, big_, truncated_, nan_, folder_;

  QString path(const QString& name) const { return dir_.path() + "/" + name; }

  std::unique_ptr<MainWindow> open_sphere() {
    auto w = std::make_unique<MainWindow>();
    w->resize(900, 640);
    w->show();
    QSignalSpy opened(&w->files(), &DocumentFiles::opened);
    w->files().new_document({sphere_}, {}, true);
    if (!opened.wait(60000)) qFatal("the sphere did not load");
    return w;
  }

 private slots:
  void initTestCase() {
    QVERIFY(dir_.isValid());
    sphere_ = testing::write_unit_sphere(path("sphere.off"), 24, 48);
    // 2 million triangles: a few seconds to read, index and prepare for display.
    big_ = QString::fromStdString(
        testing::write_file(path("big.ply").toStdString(),
                            testing::grid_mesh_text(1000, testing::GridFormat::kBinaryPly)));
    // A binary PLY cut off inside its faces.
    const std::string small = testing::grid_mesh_text(20, testing::GridFormat::kBinaryPly);
    truncated_ = QString::fromStdString(testing::write_file(path("truncated.ply").toStdString(),
                                                            small.substr(0, small.size() - 30)));
    nan_ = QString::fromStdString(testing::write_file(
        path("nan.off").toStdString(),
        "OFF\n5 3 0\n0 0 0\n1 0 0\n0 1 0\nnan 0 0\n1 1 0\n3 0 1 2\n3 0 1 3\n3 1 4 2\n"));
    folder_ = path("scan.ply");
    QVERIFY(QDir().mkpath(folder_));
  }

  /// Cancel pressed while the BVH of a 2M-triangle mesh is being built: the job ends at once
  /// (long before the load would have), nothing is added and the busy bar goes away.
  void cancelStopsALoadMidway() {
    auto w = open_sphere();
    // The whole load once, for how long it takes on this machine now.
    QElapsedTimer clock;
    clock.start();
    bool loaded = false;
    w->jobs().load({big_}, [&](ScanJobResult r) { loaded = r.scans.size() == 1; });
    w->jobs().wait();
    const qint64 whole_ms = clock.elapsed();
    QVERIFY(loaded);

    const std::string before = document_to_json(w->session().document(), "/");
    const int undo_count = w->session().undo_stack()->count();
    w->files().add_mesh(big_);  // as File › Open mesh does
    QPushButton* cancel = cancel_button(*w);
    QVERIFY(cancel && cancel->isVisible());
    // Cancel once the BVH build has begun (the status bar says so), or a third of the way in.
    clock.restart();
    bool saw_indexing = false;
    while (!saw_indexing && clock.elapsed() < whole_ms / 3) {
      QTest::qWait(5);
      saw_indexing = w->statusBar()->currentMessage().startsWith("Indexing big.ply");
    }
    QTest::qWait(50);  // well inside the build
    QVERIFY(w->jobs().busy());
    clock.restart();
    QTest::mouseClick(cancel, Qt::LeftButton);
    while (w->jobs().busy())
      QTest::qWait(2);
    const qint64 cancel_ms = clock.elapsed();
    qInfo("whole load %lld ms; from Cancel to the end of the job %lld ms", whole_ms, cancel_ms);
    // Before, the build ran to its end and the normals were computed: most of the load.
    QVERIFY2(cancel_ms * 4 < whole_ms,
             qPrintable(QString("Cancel took %1 ms of a %2 ms load").arg(cancel_ms).arg(whole_ms)));
    QVERIFY2(saw_indexing, "the status bar did not say the mesh was being indexed");
    QCOMPARE(document_to_json(w->session().document(), "/"), before);
    QCOMPARE(w->session().scans().size(), std::size_t{1});
    QCOMPARE(w->session().undo_stack()->count(), undo_count);
    QVERIFY(!busy_bar(*w)->isVisible());
    QVERIFY(!cancel->isVisible());
  }

  /// Closing the window while a 2M-triangle mesh loads (and another waits its turn) cancels
  /// both instead of waiting for them: their results say cancelled, nothing was added, and the
  /// window is closed when close() returns.
  void closingCancelsTheLoads() {
    auto w = open_sphere();
    bool first_done = false, first_cancelled = false, second_done = false, second_cancelled = false;
    w->jobs().load({big_}, [&](ScanJobResult r) {
      first_done = true;
      first_cancelled = r.cancelled;
    });
    w->jobs().load({big_}, [&](ScanJobResult r) {
      second_done = true;
      second_cancelled = r.cancelled;
    });
    QVERIFY(w->jobs().busy());
    QTest::qWait(50);  // the first load under way
    QVERIFY2(w->jobs().busy(), "the load ended before the window could be closed");
    QElapsedTimer clock;
    clock.start();
    QVERIFY(w->close());
    qInfo("close() returned %lld ms after it was called, the load running", clock.elapsed());
    QVERIFY(!w->isVisible());
    QVERIFY(!w->jobs().busy());
    QVERIFY(first_done);
    QVERIFY2(first_cancelled, "the running load was waited for, not cancelled");
    QVERIFY(second_done);
    QVERIFY2(second_cancelled, "the queued load was started, not cancelled");
    QCOMPARE(w->session().scans().size(), std::size_t{1});  // the sphere alone
  }

  void loadErrorsSayWhatIsWrong() {
    auto w = open_sphere();
    QSignalSpy messages(&w->files(), &DocumentFiles::message);
    w->files().add_mesh(truncated_);
    w->jobs().wait();
    // The reader's own words: where the file ends and in which face.
    QVERIFY2(said(messages).contains(truncated_ + ": file ends at byte "),
             qPrintable(said(messages)));
    QVERIFY2(said(messages).contains(" inside face "), qPrintable(said(messages)));
    QVERIFY(w->statusBar()->currentMessage().contains("file ends at byte"));
    messages.clear();
    w->files().add_mesh(folder_);
    w->jobs().wait();
    QVERIFY2(said(messages).contains(folder_ + ": is a directory, not a mesh file"),
             qPrintable(said(messages)));
    QCOMPARE(w->session().scans().size(), std::size_t{1});
    QVERIFY(!busy_bar(*w)->isVisible());
    QVERIFY(!cancel_button(*w)->isVisible());
  }

  /// While the error of a failed load is on screen, the load is over: no busy bar, no Cancel.
  void theBusyBarGoesWhenALoadFails() {
    auto w = open_sphere();
    qunsetenv("SKETCH3D_NO_DIALOGS");  // the real dialog, closed below
    bool saw_box = false, bar_shown = true, cancel_shown = true;
    QTimer poll;
    connect(&poll, &QTimer::timeout, [&] {
      auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget());
      if (!box) return;
      saw_box = true;
      bar_shown = busy_bar(*w)->isVisible();
      cancel_shown = cancel_button(*w)->isVisible();
      box->done(QMessageBox::Ok);
    });
    poll.start(20);
    w->files().add_mesh(truncated_);
    QTRY_VERIFY_WITH_TIMEOUT(saw_box, 30000);
    w->jobs().wait();
    poll.stop();
    qputenv("SKETCH3D_NO_DIALOGS", "1");
    QVERIFY(!bar_shown);
    QVERIFY(!cancel_shown);
  }

  void meshWarningsAreShown() {
    auto w = std::make_unique<MainWindow>();
    w->show();
    QSignalSpy opened(&w->files(), &DocumentFiles::opened);
    QSignalSpy messages(&w->files(), &DocumentFiles::message);
    w->files().new_document({nan_}, {}, true);
    QVERIFY(opened.wait(60000));
    QVERIFY2(said(messages).contains(nan_ + ": 1 vertices with NaN or infinite coordinates"),
             qPrintable(said(messages)));
    QVERIFY2(w->statusBar()->currentMessage().contains("NaN or infinite"),
             qPrintable(w->statusBar()->currentMessage()));
    // Added to a document, the same.
    messages.clear();
    w->files().add_mesh(nan_);
    w->jobs().wait();
    QVERIFY2(said(messages).contains("NaN or infinite"), qPrintable(said(messages)));
  }

  /// A scripted run whose document or mesh cannot be loaded says why on stderr and exits
  /// non-zero instead of waiting for an `opened` that never comes.
  void scriptedRunsEndWhenALoadFails() {
    const QString bad_doc =
        QString::fromStdString(testing::write_file(path("bad.sketch.json").toStdString(), "{"));
    Run r = run_app({bad_doc, "--quit"}, 30000);
    QVERIFY2(r.finished, "the run with a broken document did not end");
    QVERIFY(r.status != 0);
    QVERIFY2(r.err.contains(bad_doc), qPrintable(r.err));

    // A document whose mesh is cut off.
    Document doc;
    doc.meshes.push_back({truncated_.toStdString(), AffineTransform::identity(), "", nullptr});
    const QString with_bad_mesh = path("mesh_cut.sketch.json");
    save_document(doc, with_bad_mesh.toStdString());
    r = run_app({with_bad_mesh, "--quit"}, 30000);
    QVERIFY2(r.finished, "the run with a cut-off mesh did not end");
    QVERIFY(r.status != 0);
    QVERIFY2(r.err.contains("file ends at byte"), qPrintable(r.err));

    // A mesh given on the command line.
    r = run_app({"--mesh", folder_, "--quit"});
    QVERIFY(r.finished);
    QVERIFY(r.status != 0);
    QVERIFY2(r.err.contains(folder_ + ": is a directory, not a mesh file"), qPrintable(r.err));

    // A warning is not a failure: reported, and the run goes on.
    r = run_app({"--mesh", nan_, "--quit"});
    QVERIFY(r.finished);
    QCOMPARE(r.status, 0);
    QVERIFY2(r.err.contains("1 vertices with NaN or infinite coordinates"), qPrintable(r.err));
  }

  /// scripts/run-sample.sh (what `./setup.sh run` ends with) opens the bundled dragon in the
  /// app and passes options on; without a built app it says how to build one.
  void runSampleOpensTheSampleScanInTheApp() {
    const QString script = QString(SKETCH_SOURCE_DIR) + "/scripts/run-sample.sh";
    const QString build = QFileInfo(QString(SKETCH_APP)).absolutePath() + "/..";
    const QString png = path("sample.png");
    QProcess run;
    run.start("bash", {script, build, "--screenshot", png, "--quit"});
    const bool finished = run.waitForFinished(60000);
    if (!finished) run.kill();
    run.waitForFinished();
    const QString out =
        QString::fromLocal8Bit(run.readAllStandardOutput() + run.readAllStandardError());
    QVERIFY2(finished, "run-sample.sh did not pass --quit on to the app");
    QCOMPARE(run.exitCode(), 0);
    QVERIFY2(out.contains("/resources/sample/dragon.ply: "), qPrintable(out));
    QVERIFY2(!out.contains("lands") && !out.contains("hit the dragon"), qPrintable(out));
    QVERIFY(!QImage(png).isNull());

    QProcess unbuilt;
    unbuilt.start("bash", {script, path("no-build")});
    QVERIFY(unbuilt.waitForFinished(30000));
    QCOMPARE(unbuilt.exitCode(), 1);
    QVERIFY(QString::fromLocal8Bit(unbuilt.readAllStandardError()).contains("is not built"));
  }
};

QTEST_MAIN(LoadingTest)
#include "loading_test.moc"
