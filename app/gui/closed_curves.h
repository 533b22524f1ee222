// SPDX-License-Identifier: GPL-3.0-or-later
// What the app does to a curve as a closed outline: Edit › Close curve (a drawn stroke or an
// imported curve closes along the surface), and Edit › Region side (the next click on the mesh
// says which side of the closed curve is its region, instead of the smaller side). Each is one
// undo step; locked annotations are left alone, with a message.
#pragma once

#include <QObject>
#include <QString>

#include "sketch/strokes/surface_hit.h"

namespace sketch::gui {

class Session;

class ClosedCurves : public QObject {
  Q_OBJECT
 public:
  ClosedCurves(Session& session, QObject* parent);

  /// Closes annotation `id` (a stroke or a curve). False, with a message saying why, when it
  /// cannot: not a stroke or curve, closed already, in pieces, ends a hole separates, locked.
  bool close(int id);
  /// Waits for pick() to choose the region side of closed annotation `id`; false (with a
  /// message) when `id` is not a closed curve on a mesh.
  bool choose_side(int id);
  bool choosing_side() const { return side_of_ != 0; }
  /// A click on the scene while choosing: true when it was taken (the side set, or refused
  /// with a message because the click is not on the curve's mesh).
  bool pick(const SurfaceHit* hit);

 signals:
  void message(const QString& text);

 private:
  Session& session_;
  int side_of_ = 0;
};

}  // namespace sketch::gui
