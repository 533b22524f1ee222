// SPDX-License-Identifier: GPL-3.0-or-later
#include "scan_jobs.h"

#include <QCoreApplication>
#include <QFileInfo>
#include <QProgressBar>
#include <QPushButton>
#include <QStatusBar>
#include <QtConcurrent/QtConcurrentRun>

#include <cstdio>

namespace sketch::gui {

ScanJobs::ScanJobs(QStatusBar* status_bar)
    : QObject(status_bar),
      bar_(new QProgressBar),
      cancel_button_(new QPushButton(tr("Cancel"))),
      status_bar_(status_bar) {
  bar_->setMaximumWidth(180);
  bar_->setRange(0, 0);  // busy: readers report no progress of their own
  bar_->setVisible(false);
  cancel_button_->setVisible(false);
  status_bar->addPermanentWidget(bar_);
  status_bar->addPermanentWidget(cancel_button_);
  connect(cancel_button_, &QPushButton::clicked, this, &ScanJobs::cancel);
}

ScanJobs::~ScanJobs() {
  queue_.clear();  // quitting: no load is of use any more, nor are the callers still there
  cancel();
  wait();
}

void ScanJobs::cancel_all() {
  std::vector<Pending> queued = std::move(queue_);
  queue_.clear();
  cancel();
  for (Pending& p : queued) {
    ScanJobResult cancelled;
    cancelled.cancelled = true;
    p.done(std::move(cancelled));
  }
}

void ScanJobs::cancel() {
  if (!cancel_ || !watcher_) return;
  cancel_->cancel();
  status_bar_->showMessage(tr("Cancelling…"));
}

void ScanJobs::load(const QStringList& paths, std::function<void(ScanJobResult)> done) {
  queue_.push_back({paths, std::move(done)});
  if (!watcher_) start_next();
}

void ScanJobs::start_next() {
  if (queue_.empty()) {
    bar_->setVisible(false);
    cancel_button_->setVisible(false);
    return;
  }
  Pending job = std::move(queue_.front());
  queue_.erase(queue_.begin());
  cancel_ = std::make_shared<CancelToken>();
  auto cancel = cancel_;
  bar_->setVisible(true);
  cancel_button_->setVisible(true);
  status_bar_->showMessage(tr("Loading %1…").arg(QFileInfo(job.paths.value(0)).fileName()));
  watcher_ = new QFutureWatcher<ScanJobResult>(this);
  connect(
      watcher_, &QFutureWatcher<ScanJobResult>::finished, this, [this, done = std::move(job.done)] {
        ScanJobResult result = watcher_->result();
        watcher_->deleteLater();
        watcher_ = nullptr;
        // The load is over: no busy bar or Cancel behind what `done` shows (an error dialog).
        bar_->setVisible(false);
        cancel_button_->setVisible(false);
        if (result.cancelled)
          status_bar_->showMessage(tr("Loading cancelled"), 4000);
        else
          status_bar_->clearMessage();
        for (const LoadedScan& scan : result.scans)
          std::fprintf(stderr, "sketch3d: %s: %zu triangles, read in %.0f ms, BVH in %.0f ms\n",
                       scan.path.c_str(), scan.mesh->triangle_count(), scan.load_ms, scan.build_ms);
        done(std::move(result));
        if (!watcher_) start_next();  // unless `done` started a job of its own
      });
  // Stage messages are posted to the status bar (the UI thread) while the job runs.
  QStatusBar* bar = status_bar_;
  watcher_->setFuture(QtConcurrent::run([paths = job.paths, cancel, bar] {
    ScanJobResult r;
    for (const QString& p : paths) {
      const QString name = QFileInfo(p).fileName();
      auto stage = [&](LoadStage s) {
        const QString text = s == LoadStage::reading    ? tr("Reading %1…").arg(name)
                             : s == LoadStage::indexing ? tr("Indexing %1…").arg(name)
                                                        : tr("Preparing %1 for display…").arg(name);
        QMetaObject::invokeMethod(
            bar,
            [bar, text, cancel] {
              if (!cancel->requested()) bar->showMessage(text);
            },
            Qt::QueuedConnection);
      };
      try {
        r.scans.push_back(load_scan(p.toStdString(), cancel.get(), stage));
      } catch (const Cancelled&) {
        r.cancelled = true;
        break;
      } catch (const std::exception& e) {
        r.error = QString::fromStdString(e.what());
        break;
      }
    }
    // Cancel pressed as the last scan was finishing: the user still asked for nothing.
    if (cancel->requested()) r.cancelled = true;
    return r;
  }));
}

void ScanJobs::wait() {
  while (watcher_ || !queue_.empty()) {
    if (watcher_) watcher_->waitForFinished();
    QCoreApplication::processEvents();
  }
}

}  // namespace sketch::gui
