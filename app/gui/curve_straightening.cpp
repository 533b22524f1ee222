// SPDX-License-Identifier: GPL-3.0-or-later
#include "curve_straightening.h"

#include <QObject>

#include "annotation_commands.h"
#include "session.h"
#include "sketch/geodesics/straighten.h"

namespace sketch::gui {

QString straighten_annotation(Session& session, int id, bool* done) {
  if (done) *done = false;
  const Document& doc = session.document();
  const AnnotationInfo* info = doc.annotation(id);
  if (!info) return QObject::tr("Select a stroke or curve to straighten");
  const SurfacePath* path = nullptr;
  for (const DrawnStroke& s : doc.strokes)
    if (s.info.id == id) {
      if (s.paths.size() != 1)
        return QObject::tr("Cannot straighten #%1: it is in %2 pieces").arg(id).arg(s.paths.size());
      path = &s.paths[0];
    }
  for (const SurfaceCurve& c : doc.curves)
    if (c.info.id == id) path = &c.path;
  if (!path) return QObject::tr("Only strokes and curves straighten; #%1 is a markup").arg(id);
  SurfaceCurve taut;
  try {
    taut.path = straighten(session.scene(), *path);
  } catch (const PathError& e) {
    return QObject::tr("Cannot straighten #%1: %2").arg(id).arg(e.what());
  }
  ImportedParts parts = session.imported_parts();
  const int new_id = parts.next_id++;
  taut.info.id = new_id;
  taut.info.label = info->label.empty() ? "" : info->label + " (straightened)";
  taut.info.category = info->category;
  taut.origin = "straightened";
  taut.color = session.color;
  const double before = path->length(), after = taut.path.length();
  parts.curves.push_back(std::move(taut));
  session.undo_stack()->push(
      new ImportCommand(session, std::move(parts), QObject::tr("Straighten #%1").arg(id)));
  if (done) *done = true;
  return QObject::tr("#%1 straightened: %2 instead of %3")
      .arg(new_id)
      .arg(after, 0, 'g', 6)
      .arg(before, 0, 'g', 6);
}

}  // namespace sketch::gui
