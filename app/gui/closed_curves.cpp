// SPDX-License-Identifier: GPL-3.0-or-later
#include "closed_curves.h"

#include "annotation_commands.h"
#include "document_commands.h"
#include "session.h"

namespace sketch::gui {

ClosedCurves::ClosedCurves(Session& session, QObject* parent)
    : QObject(parent), session_(session) {}

bool ClosedCurves::close(int id) {
  const Document& doc = session_.document();
  const AnnotationInfo* info = doc.annotation(id);
  if (!info) {
    emit message(tr("Select a stroke or curve to close"));
    return false;
  }
  if (doc.locked(*info)) {
    emit message(tr("#%1's category is locked").arg(id));
    return false;
  }
  try {
    for (std::size_t i = 0; i < doc.strokes.size(); ++i) {
      if (doc.strokes[i].info.id != id) continue;
      DrawnStroke s = doc.strokes[i];
      close_stroke(s, session_.scene());
      session_.undo_stack()->push(new EditStrokeCommand(session_, i, std::move(s), tr("Close")));
      return true;
    }
    for (const SurfaceCurve& c : doc.curves) {
      if (c.info.id != id) continue;
      if (c.path.closed) throw std::invalid_argument("the curve is closed already");
      SurfaceCurve after = c;
      close_path(session_.scene(), after.path);
      session_.undo_stack()->push(
          new CurveCommand(session_, std::move(after), tr("Close #%1").arg(id)));
      return true;
    }
  } catch (const std::exception& e) {  // PathError, std::invalid_argument
    emit message(tr("Cannot close #%1: %2").arg(id).arg(e.what()));
    return false;
  }
  emit message(tr("Only strokes and curves close; #%1 is a markup").arg(id));
  return false;
}

namespace {

/// The closed path of annotation `id` on a mesh, or nullptr.
const SurfacePath* closed_path(const Document& doc, int id) {
  for (const DrawnStroke& s : doc.strokes)
    if (s.info.id == id && s.closed && s.paths.size() == 1) return &s.paths[0];
  for (const SurfaceCurve& c : doc.curves)
    if (c.info.id == id && c.path.closed) return &c.path;
  return nullptr;
}

}  // namespace

bool ClosedCurves::choose_side(int id) {
  const SurfacePath* path = closed_path(session_.document(), id);
  if (!path || path->points.empty() || path->points.front().triangle < 0) {
    emit message(tr("Select a closed curve on a mesh to choose its region's side"));
    return false;
  }
  side_of_ = id;
  emit message(tr("Click the side of #%1 that is its region").arg(id));
  return true;
}

bool ClosedCurves::pick(const SurfaceHit* hit) {
  if (!side_of_) return false;
  const int id = side_of_;
  side_of_ = 0;
  const Document& doc = session_.document();
  const SurfacePath* path = closed_path(doc, id);
  if (!path) return true;  // gone (undone) meanwhile
  if (!hit || hit->surface != path->points.front().surface) {
    emit message(tr("That is not on #%1's mesh: its region is as it was").arg(id));
    return true;
  }
  SurfaceHit seed = *hit;
  seed.t = 0;
  for (std::size_t i = 0; i < doc.strokes.size(); ++i)
    if (doc.strokes[i].info.id == id) {
      DrawnStroke s = doc.strokes[i];
      s.region = RegionSide{seed};
      session_.undo_stack()->push(
          new EditStrokeCommand(session_, i, std::move(s), tr("Region side")));
      return true;
    }
  for (const SurfaceCurve& c : doc.curves)
    if (c.info.id == id) {
      SurfaceCurve after = c;
      after.region = RegionSide{seed};
      session_.undo_stack()->push(
          new CurveCommand(session_, std::move(after), tr("Region side of #%1").arg(id)));
    }
  return true;
}

}  // namespace sketch::gui
