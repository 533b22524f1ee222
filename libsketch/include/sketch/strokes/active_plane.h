// SPDX-License-Identifier: BSD-3-Clause
// The active plane: which surfaces a stroke may land on, given its placement and the drawing
// plane the user chose. One rule for the app, the CLI and the plugin.
#pragma once

#include <optional>

#include "sketch/strokes/scene.h"
#include "sketch/strokes/stroke.h"

namespace sketch {

/// The scene surface of the scene's `plane`-th drawing plane (planes counted in the order they
/// were added, from 0), or nullopt when the scene has no such plane.
std::optional<int> plane_surface(const Scene& scene, int plane);

/// The settings a stroke is drawn with when `active_plane` (a plane counted as in
/// plane_surface) is the active drawing plane. The rule:
///   - Placement::plane draws on the active plane only, never on another plane;
///   - Placement::meshes_then_plane draws on any mesh, and where no mesh is hit, on the active
///     plane only;
///   - Placement::meshes and Placement::first_hit_depth are not about planes: `settings` is
///     returned as it is.
/// For the two plane placements, `surfaces` becomes every mesh of the scene, then the active
/// plane (the placement itself keeps Placement::plane off the meshes); the stroke keeps that
/// list, so projecting it again later (`fit --reproject`) uses the same plane. When the scene
/// has no plane `active_plane`, `settings` is returned as it is.
/// The app's active plane is the one chosen in the plane panel; the CLI's is the first --plane.
StrokeSettings on_active_plane(StrokeSettings settings, const Scene& scene, int active_plane);

}  // namespace sketch
