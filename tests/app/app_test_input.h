// SPDX-License-Identifier: GPL-3.0-or-later
// Shared by the app's widget tests: real mouse events sent to a widget.
#pragma once

#include <QApplication>
#include <QMouseEvent>
#include <QWidget>

namespace sketch::testing {

/// A mouse event sent to `w` at `pos` (widget coordinates): a press or move holds `button`, a
/// release lets it go.
inline void send_mouse(QWidget* w, QEvent::Type type, QPointF pos, Qt::MouseButton button) {
  const Qt::MouseButtons buttons = type == QEvent::MouseButtonRelease ? Qt::NoButton : button;
  QMouseEvent e(type, pos, w->mapToGlobal(pos.toPoint()), button, buttons, Qt::NoModifier);
  QApplication::sendEvent(w, &e);
}

/// A press and release of the left button at `pos`.
inline void click(QWidget* w, QPointF pos) {
  send_mouse(w, QEvent::MouseButtonPress, pos, Qt::LeftButton);
  send_mouse(w, QEvent::MouseButtonRelease, pos, Qt::LeftButton);
}

/// A left-button drag through point(0), point(1), ..., point(n): pressed at the first, moved
/// through the others, released at the last (a stroke drawn with the mouse).
template <class Point>
void drag_through(QWidget* w, int n, Point&& point) {
  send_mouse(w, QEvent::MouseButtonPress, point(0), Qt::LeftButton);
  for (int i = 1; i <= n; ++i)
    send_mouse(w, QEvent::MouseMove, point(i), Qt::LeftButton);
  send_mouse(w, QEvent::MouseButtonRelease, point(n), Qt::LeftButton);
}

}  // namespace sketch::testing
