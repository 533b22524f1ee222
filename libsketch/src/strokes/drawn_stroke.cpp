// SPDX-License-Identifier: BSD-3-Clause
#include "sketch/strokes/drawn_stroke.h"

#include <algorithm>

namespace sketch {
namespace {

void set_width(DrawnStroke& drawn) {
  drawn.width = drawn.stroke.settings.width_px * drawn.curve.pixel;
}

}  // namespace

DrawnStroke draw_stroke(const Scene& scene, Stroke stroke) {
  DrawnStroke drawn;
  drawn.stroke = std::move(stroke);
  reproject(drawn, scene);
  return drawn;
}

void refit(DrawnStroke& drawn) {
  drawn.curve = fit_stroke(drawn.stroke, drawn.projection);
  set_width(drawn);
}

void reproject(DrawnStroke& drawn, const Scene& scene) {
  drawn.projection = project_stroke(scene, drawn.stroke);
  refit(drawn);
}

std::size_t follow_surfaces(DrawnStroke& drawn, const Scene& scene) {
  std::size_t moved = 0;
  const Camera& camera = drawn.stroke.camera;
  const Vec3d w = camera.frame().w;
  for (auto& point : drawn.projection.points) {
    if (!point || point->surface < 0 || point->surface >= scene.surface_count()) continue;
    if (scene.kind(point->surface) != SurfaceKind::mesh) continue;
    auto now = scene.reattach(*point);
    if (!now) continue;
    // Face the normal towards the camera the stroke was drawn with.
    const Vec3d view = camera.parallel_projection ? w : now->point - camera.position;
    if (dot(now->normal, view) > 0) now->normal = -now->normal;
    now->t = dot(now->point - camera.position, view) / std::max(length(view), 1e-300);
    if (!(now->point == point->point)) ++moved;
    *point = *now;
  }
  refit(drawn);
  return moved;
}

}  // namespace sketch
