// SPDX-License-Identifier: GPL-3.0-or-later
#include "measurements_panel.h"

#include <QAction>
#include <QApplication>
#include <QClipboard>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QKeyEvent>
#include <QMainWindow>
#include <QPushButton>
#include <QSaveFile>
#include <QTableWidget>
#include <QToolButton>
#include <QUndoStack>
#include <QVBoxLayout>
#include <QtConcurrent/QtConcurrentRun>

#include <atomic>
#include <cmath>
#include <limits>
#include <optional>
#include <sstream>

#include "geodesic/surface_distances.h"
#include "session.h"

namespace sketch::gui {

/// The scene as it was when the meshes last changed (keeping the meshes alive) and the
/// distances solved on it. The worker solves; the GUI thread reads the answers.
struct MeasurementsPanel::Along {
  explicit Along(const Scene& from) : scene(from), distances(scene) {}
  Scene scene;
  geodesic::SurfaceDistances distances;
  std::atomic<bool> closing = false;  ///< the panel is going: stop between pairs
};
namespace {

bool no_dialogs() {
  return qEnvironmentVariableIsSet("SKETCH3D_NO_DIALOGS");
}

/// A cell that sorts by its number (held in Qt::UserRole), not its text; empty cells first.
class NumberItem : public QTableWidgetItem {
 public:
  NumberItem(std::optional<double> value, char format, int precision) {
    if (!value) return;
    setData(Qt::UserRole, *value);
    setText(QString::number(*value, format, precision));
    setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
  }
  bool operator<(const QTableWidgetItem& other) const override {
    const QVariant a = data(Qt::UserRole), b = other.data(Qt::UserRole);
    const double lo = -std::numeric_limits<double>::infinity();
    return (a.isValid() ? a.toDouble() : lo) < (b.isValid() ? b.toDouble() : lo);
  }
};

QString unit_text(const std::string& unit) {
  if (unit == "um") return QStringLiteral("µm");
  return QString::fromStdString(unit);
}

}  // namespace

QString measurement_header(const QString& name, const std::string& unit, int power) {
  if (unit.empty()) return name;
  const QString u = unit_text(unit);
  return QString("%1 (%2%3)").arg(name, u, power == 2 ? QStringLiteral("²") : QString());
}

MeasurementsPanel::MeasurementsPanel(Session& session, QWidget* parent)
    : QDockWidget(tr("Measurements"), parent),
      session_(session),
      table_(new QTableWidget(0, column_count)),
      copy_(new QPushButton(tr("Copy"))),
      export_(new QAction(tr("Export CSV…"), this)),
      solver_(new QFutureWatcher<void>(this)) {
  setObjectName("measurements_panel");
  auto* body = new QWidget;
  auto* layout = new QVBoxLayout(body);
  layout->setContentsMargins(4, 4, 4, 4);
  table_->setObjectName("measurements_table");
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  table_->setAlternatingRowColors(true);
  table_->verticalHeader()->hide();
  table_->verticalHeader()->setDefaultSectionSize(22);
  table_->horizontalHeader()->setStretchLastSection(false);
  table_->horizontalHeader()->setSortIndicator(id, Qt::AscendingOrder);
  table_->setSortingEnabled(true);
  table_->installEventFilter(this);
  layout->addWidget(table_);
  auto* buttons = new QHBoxLayout;
  copy_->setToolTip(tr("Copy the table as CSV (Ctrl+C in the table)"));
  buttons->addWidget(copy_);
  auto* export_button = new QToolButton;
  export_button->setDefaultAction(export_);
  buttons->addWidget(export_button);
  buttons->addStretch();
  layout->addLayout(buttons);
  setWidget(body);
  set_headers();

  timer_.setSingleShot(true);
  timer_.setInterval(200);
  connect(&timer_, &QTimer::timeout, this, &MeasurementsPanel::refresh);
  connect(solver_, &QFutureWatcher<void>::finished, this, [this] {
    // Show the answers (and solve what came up meanwhile); hidden, only note it.
    if (isVisible()) {
      refresh();
    } else {
      stale_ = true;
    }
  });
  connect(copy_, &QPushButton::clicked, this, &MeasurementsPanel::copy);
  connect(export_, &QAction::triggered, this, &MeasurementsPanel::export_csv);
  connect(&session_, &Session::strokes_changed, this, &MeasurementsPanel::schedule);
  connect(&session_, &Session::meshes_changed, this, [this] {
    along_.reset();
    schedule();
  });
  connect(&session_, &Session::planes_changed, this, &MeasurementsPanel::schedule);
  connect(session_.undo_stack(), &QUndoStack::indexChanged, this, &MeasurementsPanel::schedule);
  connect(this, &QDockWidget::visibilityChanged, this, [this](bool visible) {
    if (!visible) return;
    // The first time it shows, docked: tall enough for a few rows, the view keeping the rest.
    if (auto* window = qobject_cast<QMainWindow*>(parentWidget()); window && first_show_) {
      if (!isFloating()) window->resizeDocks({this}, {210}, Qt::Vertical);
    }
    first_show_ = false;
    if (stale_) refresh();
  });
  refresh();
}

MeasurementsPanel::~MeasurementsPanel() {
  if (along_) along_->closing = true;
  solver_->waitForFinished();
}

void MeasurementsPanel::schedule() {
  // Hidden, the panel only notes that it is out of date: measuring costs (areas cut the mesh).
  if (!isVisible()) {
    stale_ = true;
    return;
  }
  // Throttled: the first change starts the timer, later ones ride along with it.
  if (!timer_.isActive()) timer_.start();
}

void MeasurementsPanel::set_headers() {
  const std::string& unit = session_.document().unit;
  table_->setHorizontalHeaderLabels(
      {tr("id"), tr("kind"), tr("label"), tr("category"), measurement_header(tr("length"), unit, 1),
       measurement_header(tr("along surface"), unit, 1), measurement_header(tr("chord"), unit, 1),
       measurement_header(tr("area"), unit, 2), measurement_header(tr("perimeter"), unit, 1),
       tr("angle (°)")});
}

void MeasurementsPanel::refresh() {
  timer_.stop();
  stale_ = false;
  ++refreshes_;
  std::vector<std::pair<SurfaceHit, SurfaceHit>> unknown;
  try {
    if (!along_) along_ = std::make_shared<Along>(session_.scene());
    const geodesic::SurfaceDistances& known = along_->distances;
    const SurfaceDistance distance = [&](const SurfaceHit& a, const SurfaceHit& b) {
      if (const auto answer = known.known(a, b)) return *answer;
      unknown.emplace_back(a, b);
      return std::optional<double>{std::numeric_limits<double>::quiet_NaN()};  // not known yet
    };
    rows_ = measure_document(session_.document(), &session_.scene(), &regions_, distance);
  } catch (const std::exception& e) {
    rows_.clear();
    emit message(tr("Cannot measure the annotations: %1").arg(e.what()));
  }
  pending_ = !unknown.empty();
  if (pending_) solve_in_background(std::move(unknown));
  set_headers();
  // Sorting is off while filling (rows would move under the loop), then sorts again by the
  // column the user chose.
  table_->setSortingEnabled(false);
  table_->clearContents();
  table_->setRowCount(static_cast<int>(rows_.size()));
  for (int r = 0; r < static_cast<int>(rows_.size()); ++r) {
    const Measurement& m = rows_[static_cast<std::size_t>(r)];
    const QString note = QString::fromStdString(m.note);
    auto text = [&](const std::string& s) {
      auto* item = new QTableWidgetItem(QString::fromStdString(s));
      if (!note.isEmpty()) item->setToolTip(note);
      return item;
    };
    table_->setItem(r, id, new NumberItem(m.id, 'f', 0));
    table_->setItem(r, kind, text(m.kind));
    table_->setItem(r, label, text(m.label));
    table_->setItem(r, category, text(m.category));
    table_->setItem(r, length, new NumberItem(m.length, 'g', 6));
    table_->setItem(r, along_surface, new NumberItem(m.surface_length, 'g', 6));
    table_->setItem(r, chord, new NumberItem(m.chord, 'g', 6));
    auto* area_item = new NumberItem(m.area, 'g', 6);
    if (!note.isEmpty()) area_item->setToolTip(note);
    table_->setItem(r, area, area_item);
    table_->setItem(r, perimeter, new NumberItem(m.perimeter, 'g', 6));
    table_->setItem(r, angle, new NumberItem(m.angle_deg, 'f', 2));
  }
  table_->setSortingEnabled(true);
  table_->resizeColumnsToContents();
}

void MeasurementsPanel::solve_in_background(std::vector<std::pair<SurfaceHit, SurfaceHit>> pairs) {
  if (solver_->isRunning()) return;  // its end refreshes, which asks for these again
  solver_->setFuture(QtConcurrent::run([along = along_, pairs = std::move(pairs)] {
    for (const auto& [a, b] : pairs) {
      if (along->closing) return;
      (void)along->distances(a, b);
    }
  }));
}

void MeasurementsPanel::wait() {
  if (timer_.isActive() || stale_ || pending_) refresh();
  while (pending_) {
    solver_->waitForFinished();
    refresh();  // the answers; a pair that came up meanwhile is solved next
  }
}

QString MeasurementsPanel::csv() const {
  std::ostringstream out;
  write_measurements_csv(rows_, out);
  return QString::fromStdString(out.str());
}

void MeasurementsPanel::copy() {
  wait();  // a change not shown yet, or lengths being solved: copy all of it
  QApplication::clipboard()->setText(csv());
  emit message(tr("Copied %n measurement(s) as CSV", nullptr, static_cast<int>(rows_.size())));
}

bool MeasurementsPanel::export_to(const QString& path) {
  wait();
  QSaveFile file(path);
  const QByteArray bytes = csv().toUtf8();
  if (!file.open(QIODevice::WriteOnly) || file.write(bytes) != bytes.size() || !file.commit()) {
    emit message(tr("Cannot write %1: %2").arg(path, file.errorString()));
    return false;
  }
  emit message(tr("Measurements written to %1").arg(path));
  return true;
}

void MeasurementsPanel::export_csv() {
  QString suggested = "measurements.csv";
  if (const QString doc = session_.path(); !doc.isEmpty()) {
    const QFileInfo info(doc);
    QString base = info.fileName();
    const QString ending = ".sketch.json";
    if (base.endsWith(ending)) base.chop(ending.size());
    suggested = info.dir().filePath(base + ".measurements.csv");
  } else {
    suggested = QDir::current().filePath(suggested);
  }
  if (no_dialogs()) {
    export_to(suggested);
    return;
  }
  const QString path = QFileDialog::getSaveFileName(this, tr("Export measurements"), suggested,
                                                    tr("CSV files (*.csv)"));
  if (!path.isEmpty()) export_to(path);
}

bool MeasurementsPanel::eventFilter(QObject* watched, QEvent* event) {
  if (watched == table_ &&
      (event->type() == QEvent::ShortcutOverride || event->type() == QEvent::KeyPress) &&
      static_cast<QKeyEvent*>(event)->matches(QKeySequence::Copy)) {
    // The whole table as CSV, not only the current cell (the view's own Ctrl+C).
    event->accept();
    if (event->type() == QEvent::KeyPress) copy();
    return true;
  }
  return QDockWidget::eventFilter(watched, event);
}

}  // namespace sketch::gui
