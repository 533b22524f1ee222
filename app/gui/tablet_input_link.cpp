// SPDX-License-Identifier: GPL-3.0-or-later
#include "tablet_input_link.h"

#include "sketch/tablet/recording_header.h"

namespace sketch::gui {

using namespace sketch::tablet;

namespace {

std::unique_ptr<RecordingTap> make_tap(std::unique_ptr<TabletDevice> device, RecordingTap*& out) {
  auto tap = std::make_unique<RecordingTap>(std::move(device));
  out = tap.get();
  return tap;
}

}  // namespace

TabletLink::TabletLink(std::unique_ptr<TabletDevice> device, QString name, QObject* parent)
    : QObject(parent),
      name_(std::move(name)),
      tap_(nullptr),
      session_(make_tap(std::move(device), tap_),
               TabletCallbacks{
                   .on_report =
                       [this](const TabletReport& r) {
                         QMetaObject::invokeMethod(
                             this,
                             [this, r] {
                               if (on_report) on_report(r);
                             },
                             Qt::QueuedConnection);
                       },
                   .on_session_end =
                       [this](SessionEnd end, const std::string& message) {
                         if (end != SessionEnd::device_lost) return;
                         QMetaObject::invokeMethod(
                             this,
                             [this, m = QString::fromStdString(message)] {
                               if (on_lost) on_lost(m);
                             },
                             Qt::QueuedConnection);
                       },
               }) {}

TabletLink::~TabletLink() {
  stop();
}

void TabletLink::start() {
  header_ = tablet::recording_header(
      *tap_, "recorded by sketch3d (Input > Record input) from " + name_.toStdString());
  session_.start();
}

void TabletLink::stop() {
  tap_->set_recorder(nullptr);
  session_.stop();
}

const PenFieldMap& TabletLink::map() const {
  static const PenFieldMap none;
  return session_.decoder() ? session_.decoder()->map() : none;
}

}  // namespace sketch::gui
