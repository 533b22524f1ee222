// SPDX-License-Identifier: GPL-3.0-or-later
// Edit › Straighten curve: a new curve beside the selected stroke or curve, pulled taut over
// the mesh the way it was drawn (straighten()); the original stays as it was.
#pragma once

#include <QString>

namespace sketch::gui {

class Session;

/// Adds the straightened copy of annotation `id` (a stroke in one piece, or a curve without
/// samples, open, on a mesh) as a curve of origin "straightened", one undo step. Returns what
/// to tell the user: the lengths before and after, or why it cannot be done; `done` says which.
QString straighten_annotation(Session& session, int id, bool* done = nullptr);

}  // namespace sketch::gui
