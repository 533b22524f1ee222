// SPDX-License-Identifier: GPL-3.0-or-later
// Shared by the app's Qt tests: a test mesh and the check that a stroke lies on it.
#pragma once

#include <QString>

#include "sketch/mesh/mesh.h"
#include "sketch/strokes/drawn_stroke.h"

namespace sketch::testing {

/// A closed UV sphere of radius 1 at the origin (`rings` bands of `segments` quads, split into
/// triangles, plus pole fans), written as OFF to `path`. Returns `path`.
QString write_unit_sphere(const QString& path, int rings, int segments);

/// Empty when every placed point of `s` is the closest hit of its sample's camera ray found by
/// testing every triangle of `mesh` (no BVH, no scene), lies within `radius_tolerance` of the
/// unit sphere, and at least `at_least` samples were placed; otherwise what is wrong.
QString stroke_off_mesh(const TriangleMesh& mesh, const DrawnStroke& s, int at_least,
                        double radius_tolerance);

}  // namespace sketch::testing
