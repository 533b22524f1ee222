// SPDX-License-Identifier: GPL-3.0-or-later
// Exporting a region from the app: the patch a closed annotation bounds, cut out of its mesh
// and written alone (VTP, PLY or OBJ, by the file's ending), with the `region` and
// `source_triangle` face arrays where the format has face data.
#pragma once

#include <QString>

namespace sketch::gui {

class Session;

/// Writes the region of annotation `id` to `path`; the message says what was written (area,
/// faces) or why nothing was (not a closed curve on a mesh, a curve that bounds nothing, a
/// file that cannot be written). True when written.
bool export_region_of(const Session& session, int id, const QString& path, QString* message);

}  // namespace sketch::gui
