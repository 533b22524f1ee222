// SPDX-License-Identifier: GPL-3.0-or-later
// Crash recovery, end to end: the real sketch3d binary run as processes (killed with SIGKILL,
// two at once, scripted runs), each test with its own HOME and XDG folders so the user's own
// settings and recovery files are never touched. The autosave interval is made short with
// SKETCH3D_AUTOSAVE_MS. SKETCH3D_NO_DIALOGS is not set: a dialog would block the test.
#include <QCoreApplication>
#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QFileInfo>
#include <QProcess>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>
#include <fstream>
#include <functional>
#include <memory>

#include "app_test_support.h"
#include "sketch/document/document.h"

using namespace sketch;

namespace {

constexpr int kAutosaveMs = 250;
constexpr int kStartMs = 120'000;    ///< a start that loads a mesh, on a busy machine
constexpr int kScriptedMs = 60'000;  ///< a scripted run; one that waits on a dialog never ends

/// A private home: HOME, XDG_* and the runtime folder, all inside one temporary folder.
class Sandbox {
 public:
  Sandbox() {
    QVERIFY(dir_.isValid());
    for (const char* d : {"home", "data", "config", "cache", "runtime"})
      QDir().mkpath(dir_.filePath(d));
    QFile::setPermissions(dir_.filePath("runtime"),
                          QFileDevice::ReadOwner | QFileDevice::WriteOwner | QFileDevice::ExeOwner);
    env_ = QProcessEnvironment::systemEnvironment();
    env_.insert("HOME", dir_.filePath("home"));
    env_.insert("XDG_DATA_HOME", dir_.filePath("data"));
    env_.insert("XDG_CONFIG_HOME", dir_.filePath("config"));
    env_.insert("XDG_CACHE_HOME", dir_.filePath("cache"));
    env_.insert("XDG_RUNTIME_DIR", dir_.filePath("runtime"));
    env_.insert("SKETCH3D_AUTOSAVE_MS", QString::number(kAutosaveMs));
    env_.remove("SKETCH3D_NO_DIALOGS");
    sphere_ = testing::write_unit_sphere(dir_.filePath("sphere.off"), 24, 48);
    stroke_ = dir_.filePath("stroke.csv");
    std::ofstream csv(stroke_.toStdString());
    csv << "x,y,pressure,time\n";
    for (int i = 0; i <= 40; ++i) {
      const double u = i / 40.0;
      csv << 330 + 200 * u << "," << 330 + 30 * std::sin(6 * u) << ",0.8," << 0.5 * u << "\n";
    }
  }

  QString path(const QString& name) const { return dir_.filePath(name); }
  QString folder() const { return dir_.path(); }
  const QString& stroke() const { return stroke_; }
  QString recovery_folder() const { return dir_.filePath("data/sketch3d/sketch3d/recovery"); }

  /// A saved document holding the sphere and nothing else.
  QString document(const QString& name) const {
    Document doc;
    DocumentMesh mesh;
    mesh.path = sphere_.toStdString();
    doc.meshes.push_back(mesh);
    const QString path = dir_.filePath(name);
    save_document(doc, path.toStdString());
    return path;
  }

  /// Starts sketch3d with `args`; stdout and stderr are kept apart.
  std::unique_ptr<QProcess> start(const QStringList& args) const {
    auto p = std::make_unique<QProcess>();
    p->setProcessEnvironment(env_);
    p->start(SKETCH_APP, args);
    if (!p->waitForStarted(30000)) qWarning("sketch3d did not start");
    return p;
  }

  /// Runs a scripted sketch3d to its end; its stderr, or "TIMEOUT" when it did not end (it is
  /// killed then: it waits on a dialog).
  QString run(const QStringList& args, int* exit_code = nullptr) const {
    auto p = start(args);
    if (!p->waitForFinished(kScriptedMs)) {
      p->kill();
      p->waitForFinished(10000);
      return "TIMEOUT " + QString::fromLocal8Bit(p->readAllStandardError());
    }
    if (exit_code) *exit_code = p->exitStatus() == QProcess::NormalExit ? p->exitCode() : -1;
    return QString::fromLocal8Bit(p->readAllStandardError());
  }

  /// The autosave files in the recovery folder.
  QStringList autosaves() const {
    QStringList out;
    for (const QString& name : QDir(recovery_folder()).entryList({"*.sketch.json"}, QDir::Files))
      out << recovery_folder() + "/" + name;
    return out;
  }

 private:
  QTemporaryDir dir_;
  QProcessEnvironment env_;
  QString sphere_, stroke_;
};

/// The number of strokes in a document file, -1 when it cannot be read.
int strokes_in(const QString& path) {
  try {
    return static_cast<int>(load_document(path.toStdString()).strokes.size());
  } catch (const std::exception&) {
    return -1;
  }
}

/// Waits (up to `ms`) until `done` holds.
bool wait_for(const std::function<bool()>& done, int ms = kStartMs) {
  QElapsedTimer t;
  t.start();
  while (!done()) {
    if (t.elapsed() > ms) return false;
    QTest::qWait(50);
  }
  return true;
}

/// The autosave of the slot that belongs to `document`, "" when there is none.
QString autosave_of(const Sandbox& box, const QString& document) {
  for (const QString& a : box.autosaves()) {
    QFile info(QString(a).replace(".sketch.json", ".info.json"));
    if (info.open(QIODevice::ReadOnly) && info.readAll().contains(document.toUtf8()) &&
        strokes_in(a) > 0)
      return a;
  }
  return {};
}

/// sketch3d drawing a stroke into `document` and left running; returns once its autosave has
/// the stroke.
std::unique_ptr<QProcess> draw_and_autosave(const Sandbox& box, const QString& document,
                                            QString* autosave) {
  auto p = box.start({document, "--replay", box.stroke()});
  if (!wait_for([&] { return !autosave_of(box, document).isEmpty(); })) {
    qWarning("no autosave of %s: %s", qPrintable(document), p->readAllStandardError().constData());
    return p;
  }
  *autosave = autosave_of(box, document);
  QTest::qWait(4 * kAutosaveMs);  // a timer tick or more with nothing new
  return p;
}

void kill9(QProcess& p) {
  p.kill();  // SIGKILL: no destructor, no clean-up
  p.waitForFinished(10000);
}

/// The document as JSON relative to one folder, so files in different folders compare.
std::string json_of(const QString& path, const QString& folder) {
  return document_to_json(load_document(path.toStdString()), folder.toStdString());
}

}  // namespace

class RecoveryTest : public QObject {
  Q_OBJECT
 private slots:
  // (1) Killed mid-session: the next start restores that document's last autosave exactly.
  void killedSessionIsRestoredAsLastAutosaved() {
    Sandbox box;
    const QString doc = box.document("killed.sketch.json");
    QString autosave;
    auto app = draw_and_autosave(box, doc, &autosave);
    QVERIFY(!autosave.isEmpty());
    QFile last(autosave);
    QVERIFY(last.open(QIODevice::ReadOnly));
    const QByteArray autosaved = last.readAll();
    last.close();
    kill9(*app);
    QVERIFY(QFileInfo::exists(autosave));
    QCOMPARE(strokes_in(doc), 0);  // the stroke only ever reached the autosave

    const QString out = box.path("restored.sketch.json");
    int code = -1;
    const QString err = box.run({"--recover", doc, "--save", out, "--quit"}, &code);
    QCOMPARE(code, 0);
    QVERIFY2(err.contains("Restored the autosaved sketch of " + doc), qPrintable(err));
    const QString copy = box.path("last-autosave.sketch.json");
    {
      // The autosave as it was at the kill, read against the recovery folder's paths.
      const Document d = document_from_json(autosaved.toStdString(), "autosave",
                                            box.recovery_folder().toStdString());
      save_document(d, copy.toStdString());
    }
    QCOMPARE(json_of(out, box.folder()), json_of(copy, box.folder()));
    QCOMPARE(strokes_in(out), 1);
    // Saved: its recovery file is gone, and nothing is offered again.
    QVERIFY2(box.autosaves().isEmpty(), qPrintable(box.autosaves().join(", ")));
    const QString again = box.run({"--quit"});
    QVERIFY2(!again.contains("recovery file"), qPrintable(again));
  }

  // (2) Two instances at once: neither's autosave looks orphaned to anyone, a third instance's
  // save leaves both in place, and opening a document that is open elsewhere says so.
  void liveInstancesKeepTheirOwnRecoveryFiles() {
    Sandbox box;
    const QString doc_a = box.document("a.sketch.json"), doc_b = box.document("b.sketch.json");
    QString autosave_a, autosave_b;
    auto a = draw_and_autosave(box, doc_a, &autosave_a);
    QVERIFY(!autosave_a.isEmpty());
    auto b = draw_and_autosave(box, doc_b, &autosave_b);
    QVERIFY(!autosave_b.isEmpty());
    QVERIFY(autosave_a != autosave_b);
    const QString b_err = QString::fromLocal8Bit(b->readAllStandardError());
    QVERIFY2(!b_err.contains("recovery file"), qPrintable(b_err));

    // A third instance draws and saves its own document, while both live.
    const QString doc_c = box.document("c.sketch.json");
    int code = -1;
    const QString c_err =
        box.run({doc_c, "--replay", box.stroke(), "--save", doc_c, "--quit"}, &code);
    QCOMPARE(code, 0);
    QVERIFY2(!c_err.contains("recovery file"), qPrintable(c_err));
    QCOMPARE(strokes_in(doc_c), 1);
    QVERIFY(QFileInfo::exists(autosave_a));
    QVERIFY(QFileInfo::exists(autosave_b));
    QCOMPARE(box.autosaves().size(), 2);

    // A is open in its window: a second one opens an untitled copy and says why; A's file and
    // its autosave stay as they were.
    const QString d_err = box.run(
        {doc_a, "--replay", box.stroke(), "--save", box.path("copy.sketch.json"), "--quit"}, &code);
    QCOMPARE(code, 0);
    QVERIFY2(d_err.contains(doc_a + " is already open in another sketch3d window"),
             qPrintable(d_err));
    QCOMPARE(strokes_in(doc_a), 0);
    QVERIFY(QFileInfo::exists(autosave_a));

    QCOMPARE(a->state(), QProcess::Running);
    QCOMPARE(b->state(), QProcess::Running);
    // Once both are killed, both autosaves are orphans, reported by the next scripted run.
    kill9(*a);
    kill9(*b);
    const QString after = box.run({"--quit"});
    QVERIFY2(after.contains(autosave_a + " (the autosaved sketch of " + doc_a + ")"),
             qPrintable(after));
    QVERIFY2(after.contains(autosave_b + " (the autosaved sketch of " + doc_b + ")"),
             qPrintable(after));
  }

  // (3) Scripted runs with an orphan present neither block nor restore: they say where it is.
  void scriptedRunsReportOrphansWithoutBlocking() {
    Sandbox box;
    const QString doc = box.document("crashed.sketch.json");
    QString autosave;
    auto app = draw_and_autosave(box, doc, &autosave);
    QVERIFY(!autosave.isEmpty());
    kill9(*app);

    const QString note = "sketch3d: a recovery file from a crashed session is kept at " + autosave +
                         " (the autosaved sketch of " + doc + "); not offered in a scripted run";
    const QString hid = QString(SKETCH_HID_DATA) + "/synthetic/huion_hs610_256c_006d_lissajous.hid";
    const QList<QStringList> runs = {
        {"--screenshot", box.path("shot.png"), "--quit"},  // no document: the sample scan
        {doc, "--replay-hid", hid, "--replay-fast", "--quit"},
    };
    for (const QStringList& args : runs) {
      int code = -1;
      const QString err = box.run(args, &code);
      QVERIFY2(!err.startsWith("TIMEOUT"), qPrintable(args.join(' ') + ": " + err));
      QCOMPARE(code, 0);
      QVERIFY2(err.contains(note), qPrintable(args.join(' ') + ": " + err));
      QVERIFY(QFileInfo::exists(autosave));
    }
    QCOMPARE(strokes_in(doc), 0);
  }
};

QTEST_GUILESS_MAIN(RecoveryTest)
#include "recovery_test.moc"
