// SPDX-License-Identifier: GPL-3.0-or-later
// The measurements panel: measure_document()'s rows in a sortable table (lengths, chords,
// areas, perimeters, angles, in the document's unit), refreshed at most every 200 ms while the
// document changes; Copy (and Ctrl+C in the table) puts the table on the clipboard as CSV, and
// Export CSV… writes it to a file. It starts hidden (View › Measurements); while hidden it
// measures nothing, and catches up when shown. Surface lengths not solved before are solved on
// a worker thread; their cells stay empty ("being solved") until the answers come.
#pragma once

#include <QDockWidget>
#include <QFutureWatcher>
#include <QString>
#include <QTimer>

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "sketch/annotations/measurements.h"

class QAction;
class QPushButton;
class QTableWidget;

namespace sketch::gui {

class Session;

/// The header of a length-like column: "length (mm)", "area (mm²)"; no unit, no brackets.
QString measurement_header(const QString& name, const std::string& unit, int power);

class MeasurementsPanel : public QDockWidget {
  Q_OBJECT
 public:
  MeasurementsPanel(Session& session, QWidget* parent);
  ~MeasurementsPanel() override;

  QTableWidget* table() const { return table_; }
  QAction* export_action() const { return export_; }
  /// The rows shown now (as measured at the last refresh).
  const std::vector<Measurement>& rows() const { return rows_; }
  /// How many times the table was rebuilt.
  int refresh_count() const { return refreshes_; }

  /// Measures the document now and rebuilds the table. Surface lengths not known yet are left
  /// empty and solved in the background; the table is rebuilt again when they are.
  void refresh();
  /// Whether the rows shown lack surface lengths still being solved.
  bool solving() const { return pending_; }
  /// Waits until no surface length is left to solve and the table shows them all.
  void wait();
  /// The rows as CSV (write_measurements_csv).
  QString csv() const;
  /// Copies csv() to the clipboard.
  void copy();
  /// Writes csv() to `path`; false (with a message) when it cannot.
  bool export_to(const QString& path);
  /// Export CSV…: asks for a file (without dialogs, SKETCH3D_NO_DIALOGS: next to the document,
  /// or measurements.csv in the current folder for an untitled one).
  void export_csv();

  /// Columns of the table.
  enum Column {
    id,
    kind,
    label,
    category,
    length,
    along_surface,
    chord,
    area,
    perimeter,
    angle,
    column_count
  };

 signals:
  void message(const QString& text);

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  /// A change to the document: a refresh within 200 ms (one for any number of changes).
  void schedule();
  void set_headers();
  /// Solves the pairs' surface distances on a worker thread, then refreshes.
  void solve_in_background(std::vector<std::pair<SurfaceHit, SurfaceHit>> pairs);

  Session& session_;
  QTableWidget* table_;
  QPushButton* copy_;
  QAction* export_;
  QTimer timer_;
  std::vector<Measurement> rows_;
  RegionCache regions_;  ///< areas already cut: a refresh recuts only the curves that changed
  /// Geodesics already solved (lines' and open curves' surface lengths), on a copy of the
  /// scene; dropped when the meshes change.
  struct Along;
  std::shared_ptr<Along> along_;
  QFutureWatcher<void>* solver_;
  bool pending_ = false;  ///< the rows shown lack surface lengths not solved yet
  int refreshes_ = 0;
  bool stale_ = false;  ///< changes came while hidden
  bool first_show_ = true;
};

}  // namespace sketch::gui
