// SPDX-License-Identifier: BSD-3-Clause
// Markup points and the pointer: where a click puts a point (the stroke placement rule, for one
// sample), which placed point lies under the pointer, and where a dragged point slides to on
// its own surface. For the Landmark, Line and Angle tools of the app.
#pragma once

#include <cstddef>
#include <functional>
#include <optional>
#include <span>

#include "sketch/annotations/annotation.h"
#include "sketch/camera/camera.h"
#include "sketch/strokes/scene.h"
#include "sketch/strokes/stroke.h"

namespace sketch {

/// Where a click at display point (x, y) puts a point: the one sample a stroke with these
/// settings would place there (its placement and surfaces: pass them through on_active_plane()
/// first, as for a stroke). nullopt when it lands nowhere; a point on the view plane (placement
/// "first hit depth" needs a hit before it) counts as nowhere.
std::optional<SurfaceHit> place_point(const Scene& scene, const Camera& view, double x, double y,
                                      const StrokeSettings& settings);

/// A point of a markup: markups[markup].points[point].
struct MarkupPoint {
  std::size_t markup = 0;
  std::size_t point = 0;
  bool operator==(const MarkupPoint&) const = default;
};

/// The placed point nearest display point (x, y), as `view` shows it, if less than `radius_px`
/// away; of points equally near, the one nearest the eye. Points behind the eye, points without
/// a position and markups for which `pickable` is false are left out.
std::optional<MarkupPoint> point_under_pointer(
    std::span<const Markup> markups, const Camera& view, double x, double y, double radius_px,
    const std::function<bool(const Markup&)>& pickable = {});

/// Where a point on `surface` goes when dragged to display point (x, y): the ray's hit on that
/// surface alone, so it slides over its mesh or plane and never jumps to another. nullopt when
/// the ray misses it (the point then stays where it was).
std::optional<SurfaceHit> slide_point(const Scene& scene, const Camera& view, double x, double y,
                                      int surface);

}  // namespace sketch
