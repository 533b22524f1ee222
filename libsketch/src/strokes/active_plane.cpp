// SPDX-License-Identifier: BSD-3-Clause
#include "sketch/strokes/active_plane.h"

namespace sketch {

std::optional<int> plane_surface(const Scene& scene, int plane) {
  if (plane < 0) return std::nullopt;
  int seen = 0;
  for (int s = 0; s < scene.surface_count(); ++s) {
    if (scene.kind(s) != SurfaceKind::plane) continue;
    if (seen == plane) return s;
    ++seen;
  }
  return std::nullopt;
}

StrokeSettings on_active_plane(StrokeSettings settings, const Scene& scene, int active_plane) {
  if (settings.placement != Placement::plane && settings.placement != Placement::meshes_then_plane)
    return settings;
  const std::optional<int> plane = plane_surface(scene, active_plane);
  if (!plane) return settings;
  settings.surfaces.clear();
  for (int s = 0; s < scene.surface_count(); ++s)
    if (scene.kind(s) == SurfaceKind::mesh) settings.surfaces.push_back(s);
  settings.surfaces.push_back(*plane);
  return settings;
}

}  // namespace sketch
