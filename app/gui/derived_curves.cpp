// SPDX-License-Identifier: GPL-3.0-or-later
#include "derived_curves.h"

#include <QObject>

#include "annotation_commands.h"
#include "session.h"
#include "sketch/geodesics/straighten.h"
#include "sketch/geodesics/surface_projection.h"

namespace sketch::gui {
namespace {

/// The bound path of annotation `id` (a stroke in one piece, or a curve), or nullptr with why
/// not in `why`.
const SurfacePath* path_of(const Document& doc, int id, const QString& verb, QString* why) {
  if (!doc.annotation(id)) {
    *why = QObject::tr("Select a stroke or curve to %1").arg(verb);
    return nullptr;
  }
  for (const DrawnStroke& s : doc.strokes)
    if (s.info.id == id) {
      if (s.paths.size() == 1) return &s.paths[0];
      *why = QObject::tr("Cannot %1 #%2: it is in %3 pieces").arg(verb).arg(id).arg(s.paths.size());
      return nullptr;
    }
  for (const SurfaceCurve& c : doc.curves)
    if (c.info.id == id) return &c.path;
  *why = QObject::tr("Only strokes and curves %1; #%2 is a markup").arg(verb).arg(id);
  return nullptr;
}

/// Adds `curve` (path and origin set) beside annotation `id`, labelled after it, in its
/// category; returns the new id.
int add_beside(Session& session, int id, SurfaceCurve curve, const QString& what) {
  const AnnotationInfo& info = *session.document().annotation(id);
  ImportedParts parts = session.imported_parts();
  const int new_id = parts.next_id++;
  curve.info.id = new_id;
  curve.info.label = info.label.empty() ? "" : info.label + " (" + curve.origin + ")";
  curve.info.category = info.category;
  curve.color = session.color;
  parts.curves.push_back(std::move(curve));
  session.undo_stack()->push(new ImportCommand(session, std::move(parts), what));
  return new_id;
}

}  // namespace

QString straighten_annotation(Session& session, int id, bool* done) {
  if (done) *done = false;
  QString why;
  const SurfacePath* path = path_of(session.document(), id, QObject::tr("straighten"), &why);
  if (!path) return why;
  SurfaceCurve taut;
  try {
    taut.path = straighten(session.scene(), *path);
  } catch (const PathError& e) {
    return QObject::tr("Cannot straighten #%1: %2").arg(id).arg(e.what());
  }
  taut.origin = "straightened";
  const double before = path->length(), after = taut.path.length();
  const int new_id =
      add_beside(session, id, std::move(taut), QObject::tr("Straighten #%1").arg(id));
  if (done) *done = true;
  return QObject::tr("#%1 straightened: %2 instead of %3")
      .arg(new_id)
      .arg(after, 0, 'g', 6)
      .arg(before, 0, 'g', 6);
}

QString project_annotation(Session& session, int id, bool* done) {
  if (done) *done = false;
  QString why;
  const SurfacePath* path = path_of(session.document(), id, QObject::tr("project"), &why);
  if (!path) return why;
  const double reach = 0.05 * length(session.bounds().diagonal());
  ProjectedPath projected;
  try {
    projected = project_onto_surface(session.scene(), *path, reach);
  } catch (const PathError& e) {
    return QObject::tr("Cannot project #%1 onto a mesh: %2").arg(id).arg(e.what());
  }
  SurfaceCurve on_mesh;
  on_mesh.path = std::move(projected.path);
  on_mesh.origin = "projected";
  const int new_id = add_beside(session, id, std::move(on_mesh),
                                QObject::tr("Project #%1 onto the surface").arg(id));
  if (done) *done = true;
  return QObject::tr("#%1 projected onto the surface: %2 points moved, median %3, max %4")
      .arg(new_id)
      .arg(projected.residuals.size())
      .arg(projected.median_residual, 0, 'g', 4)
      .arg(projected.max_residual, 0, 'g', 4);
}

}  // namespace sketch::gui
