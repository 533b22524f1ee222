// SPDX-License-Identifier: GPL-3.0-or-later
// Shared by the app's widget tests: the main window on a mesh, looked at from a fixed camera.
#pragma once

#include <QApplication>
#include <QDockWidget>
#include <QSignalSpy>
#include <QTest>

#include <memory>

#include "document_files.h"
#include "main_window.h"
#include "session.h"
#include "sketch_view.h"

namespace sketch::testing {

/// A 900 x 640 main window with a new document on `mesh`, its view looking down -z from
/// (0, 0, 6) with a 30° view angle, rendered and made the active window (Xvfb has no window
/// manager to activate windows, and shortcuts need an active one).
inline std::unique_ptr<gui::MainWindow> window_on(const QString& mesh) {
  auto w = std::make_unique<gui::MainWindow>();
  w->resize(900, 640);
  w->show();
  QSignalSpy opened(&w->files(), &gui::DocumentFiles::opened);
  w->files().new_document({mesh}, {}, false);
  if (!opened.wait(60000)) qFatal("the mesh did not load");
  QTest::qWait(50);
  Camera c;
  c.position = {0, 0, 6};
  c.focal_point = {0, 0, 0};
  c.view_up = {0, 1, 0};
  c.view_angle = 30;
  w->view().camera_controller().apply(c);
  w->view().render();
  QApplication::setActiveWindow(w.get());
  return w;
}

/// A `width` x `height` main window with a new document on `scan`, its panels hidden (a panel
/// that grows would resize the view under the clicks), the view reset onto the scan and then
/// zoomed by `zoom`, rendered and made the active window.
inline std::unique_ptr<gui::MainWindow> view_only_on(const QString& scan, int width, int height,
                                                     double zoom) {
  auto w = std::make_unique<gui::MainWindow>();
  w->resize(width, height);
  w->show();
  QSignalSpy opened(&w->files(), &gui::DocumentFiles::opened);
  w->files().new_document({scan}, {}, false);
  if (!opened.wait(60000)) qFatal("the scan did not load");
  QTest::qWait(50);
  for (QDockWidget* dock : w->findChildren<QDockWidget*>())
    dock->hide();
  QTest::qWait(100);  // the view takes the window's width (and the camera its viewport)
  w->view().camera_controller().reset(w->session().bounds());
  w->view().camera_controller().zoom(zoom);
  w->view().render();
  QApplication::setActiveWindow(w.get());
  return w;
}

}  // namespace sketch::testing
