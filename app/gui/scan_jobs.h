// SPDX-License-Identifier: GPL-3.0-or-later
// Loading scans in the background, with a progress bar and Cancel in the status bar; the UI
// never waits for a reader or a BVH build.
#pragma once

#include <QFutureWatcher>
#include <QObject>
#include <QStringList>

#include <functional>
#include <memory>
#include <vector>

#include "scan_loading.h"

class QProgressBar;
class QPushButton;
class QStatusBar;

namespace sketch::gui {

struct ScanJobResult {
  std::vector<LoadedScan> scans;
  QString error;  ///< non-empty when a file could not be loaded (then scans is incomplete)
  bool cancelled = false;
};

class ScanJobs : public QObject {
  Q_OBJECT
 public:
  explicit ScanJobs(QStatusBar* status_bar);
  ~ScanJobs() override;

  /// Loads `paths` in order on a worker thread, then calls `done` on the UI thread. A job
  /// started while another runs waits for it. The status bar says which file is being read,
  /// indexed or prepared for display; the busy bar and Cancel are gone before `done` runs.
  void load(const QStringList& paths, std::function<void(ScanJobResult)> done);
  bool busy() const { return watcher_ != nullptr; }
  /// Blocks until the running job (if any) has delivered its result (tests, quitting).
  void wait();
  /// What Cancel does: the running job stops within milliseconds (its result says cancelled).
  void cancel();
  /// Closing the window: cancels the running job and every queued one (their `done` is called
  /// at once with a cancelled result), so that wait() returns within milliseconds.
  void cancel_all();

 private:
  void start_next();
  struct Pending {
    QStringList paths;
    std::function<void(ScanJobResult)> done;
  };
  std::vector<Pending> queue_;
  QFutureWatcher<ScanJobResult>* watcher_ = nullptr;
  std::shared_ptr<CancelToken> cancel_;
  QProgressBar* bar_;
  QPushButton* cancel_button_;
  QStatusBar* status_bar_;
};

}  // namespace sketch::gui
