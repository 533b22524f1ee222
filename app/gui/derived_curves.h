// SPDX-License-Identifier: GPL-3.0-or-later
// Curves made from the selected stroke or curve, added beside it (the original stays as it
// was): Edit › Straighten curve (pulled taut over the mesh the way it was drawn) and Edit ›
// Project onto surface (a curve on a plane or anywhere, moved onto the mesh point by point).
#pragma once

#include <QString>

namespace sketch::gui {

class Session;

/// Adds the straightened copy of annotation `id` (a stroke in one piece, or a curve without
/// samples, open, on a mesh) as a curve of origin "straightened", one undo step. Returns what
/// to tell the user: the lengths before and after, or why it cannot be done; `done` says which.
QString straighten_annotation(Session& session, int id, bool* done = nullptr);

/// Adds annotation `id` (a stroke in one piece or a curve, on a plane or anywhere) moved onto
/// the nearest mesh (project_onto_surface, within 5% of the meshes' diagonal) as a curve of
/// origin "projected", one undo step. Returns the residuals (median and max), or why not.
QString project_annotation(Session& session, int id, bool* done = nullptr);

}  // namespace sketch::gui
