// SPDX-License-Identifier: BSD-3-Clause
// Editing a drawn curve by its knots: the end points of its Bézier segments. A knot moved to a
// new surface point takes its two tangent handles along, and the stroke's bound polylines are
// made again from the edited curve, so every point of them stays on the surface. An edited
// stroke says so (DrawnStroke::edited) and keeps its raw samples.
#pragma once

#include <cstddef>
#include <optional>
#include <stdexcept>
#include <vector>

#include "sketch/strokes/drawn_stroke.h"

namespace sketch {

/// A knot, in curve order: piece after piece, each piece's segment starts and then its end.
/// A closed stroke's last knot is its first (the closing segment ends where the curve began):
/// it is listed once.
struct Knot {
  std::size_t piece = 0;
  std::size_t segment = 0;  ///< index into Curve3D::segments of the segment it starts
  bool end = false;         ///< the end of that segment instead (a piece's last knot)
  Vec3d position;
};

/// The curve's knots in curve order (what `sketch3d-cli edit --move-point K` numbers).
std::vector<Knot> knots(const DrawnStroke& stroke);

/// The knot nearest display point (x, y), as `view` shows the stroke, if less than `radius_px`
/// away (knots behind the eye are left out).
std::optional<std::size_t> knot_under_pointer(const DrawnStroke& stroke, const Camera& view,
                                              double x, double y, double radius_px);

/// An edit that cannot be made: the knot does not exist, the point is on another surface, or
/// the curve cannot be brought back onto its surface. Says which, in the user's words.
struct EditError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Moves knot `k` to `to` (a point on the surface the knot's piece is on: a mesh hit, a plane
/// hit, or a free point for a piece in space), its handles by the same offset, and marks the
/// stroke edited. The piece's bound polyline is made again from the curve (make_paths_from_
/// curve); the other pieces, knots and handles are unchanged. Throws EditError, leaving the
/// stroke as it was.
void move_knot(DrawnStroke& stroke, const Scene& scene, std::size_t k, const SurfaceHit& to);

/// The bound polyline of piece `piece` made from the curve rather than from the samples: the
/// curve sampled at least every `curve.spacing` (4 to 64 points a segment), each point moved to
/// the nearest point of the piece's mesh (snap-to-surface) and the points joined over it, or on
/// a plane the points themselves. Which surface: that of the piece's current path, or of its
/// first placed sample. Throws EditError when a point cannot be brought onto the surface.
SurfacePath path_from_curve(const DrawnStroke& stroke, const Scene& scene, std::size_t piece);

}  // namespace sketch
