// SPDX-License-Identifier: BSD-3-Clause
#include "sketch/strokes/drawn_stroke.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace sketch {
namespace {

void set_width(DrawnStroke& drawn) {
  drawn.width = drawn.stroke.settings.width_px * drawn.curve.pixel;
}

/// Each piece's bound polyline; a piece whose walk fails (a hole between two samples) gets an
/// empty path.
void trace_paths(DrawnStroke& drawn, const Scene& scene) {
  drawn.paths.clear();
  for (const StrokePiece& piece : drawn.projection.pieces) {
    try {
      drawn.paths.push_back(trace_piece(scene, drawn.projection, piece, drawn.stroke.camera));
    } catch (const PathError&) {
      drawn.paths.emplace_back();
    }
  }
}

/// A drawn stroke closes when it is one piece of at least three points whose first and last
/// samples are within close_px on the screen, and whose pen path is clearly longer than that
/// gap (a dot or a short dash does not close).
bool ends_meet(const DrawnStroke& drawn) {
  const double close_px = drawn.stroke.settings.close_px;
  const std::vector<PenSample>& samples = drawn.stroke.samples;
  if (!(close_px > 0) || drawn.projection.pieces.size() != 1) return false;
  const StrokePiece& piece = drawn.projection.pieces.front();
  if (piece.size() < 3 || piece.last >= samples.size()) return false;
  double pen = 0;
  for (std::size_t i = piece.first + 1; i <= piece.last; ++i)
    pen += std::hypot(samples[i].x - samples[i - 1].x, samples[i].y - samples[i - 1].y);
  const PenSample& a = samples[piece.first];
  const PenSample& b = samples[piece.last];
  return std::hypot(b.x - a.x, b.y - a.y) <= close_px && pen > 4 * close_px;
}

/// Appends to the curve's last piece the straight segment from its end back to its start,
/// the pressure going from the last value to the first.
void close_curve(Curve3D& curve) {
  if (curve.segments.empty() || curve.piece_segments.empty()) return;
  const FittedSegment& first = curve.segments.front();
  const FittedSegment& last = curve.segments.back();
  const Vec3d a = last.curve.p[3], b = first.curve.p[0];
  if (a == b) return;
  const double pa = last.pressure[3], pb = first.pressure[0];
  FittedSegment join;
  for (std::size_t k = 0; k < 4; ++k) {
    const double t = static_cast<double>(k) / 3;
    join.curve.p[k] = a + (b - a) * t;
    join.pressure[k] = pa + (pb - pa) * t;
  }
  join.curve.p[3] = b;  // exactly the start
  join.pressure[3] = pb;
  curve.segments.push_back(join);
  ++curve.piece_segments.back();
}

/// After the paths were traced again: a closed stroke closes its path again. One that no longer
/// is one piece opens (and loses its region); one whose closing walk fails keeps `closed`, with
/// an empty closed path (as a piece whose walk failed).
void keep_closed(DrawnStroke& drawn, const Scene& scene) {
  if (!drawn.closed) return;
  if (drawn.paths.size() != 1) {
    drawn.closed = false;
    drawn.region.reset();
    return;
  }
  try {
    close_path(scene, drawn.paths[0]);
  } catch (const PathError&) {
    drawn.paths[0] = SurfacePath{{}, true};
  }
}

}  // namespace

void trace_surface_paths(DrawnStroke& drawn, const Scene& scene) {
  trace_paths(drawn, scene);
  keep_closed(drawn, scene);
}

DrawnStroke draw_stroke(const Scene& scene, Stroke stroke) {
  DrawnStroke drawn;
  drawn.stroke = std::move(stroke);
  reproject(drawn, scene);
  if (ends_meet(drawn) && !drawn.curve.segments.empty()) {
    try {
      close_stroke(drawn, scene);
    } catch (const PathError&) {
      // The ends cannot be joined on the surface (a hole between them): the stroke stays open.
    }
  }
  return drawn;
}

void close_stroke(DrawnStroke& drawn, const Scene& scene) {
  if (drawn.closed) throw std::invalid_argument("the stroke is closed already");
  if (drawn.paths.size() != 1 || drawn.projection.pieces.size() != 1)
    throw std::invalid_argument("the stroke is in " + std::to_string(drawn.paths.size()) +
                                " pieces; only a stroke in one piece can close");
  if (drawn.paths.front().points.size() < 2)
    throw PathError("the stroke has no path on the surface to close");
  SurfacePath path = drawn.paths.front();
  close_path(scene, path);
  drawn.paths.front() = std::move(path);
  drawn.closed = true;
  close_curve(drawn.curve);
}

void refit(DrawnStroke& drawn) {
  if (drawn.edited) return;  // the user's edits are the curve now: never refitted away
  drawn.curve = fit_stroke(drawn.stroke, drawn.projection);
  if (drawn.closed) close_curve(drawn.curve);
  set_width(drawn);
}

void reproject(DrawnStroke& drawn, const Scene& scene) {
  drawn.projection = project_stroke(scene, drawn.stroke);
  if (drawn.edited) return;  // its curve and paths are the edited ones, not the samples'
  trace_surface_paths(drawn, scene);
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
  if (drawn.paths.size() == drawn.projection.pieces.size()) {
    // The paths are bound too: each point moves with its triangle; normals keep facing the
    // way the path's first point (a sample, facing the camera) does.
    for (std::size_t k = 0; k < drawn.paths.size(); ++k) {
      SurfacePath& path = drawn.paths[k];
      const auto& first = drawn.projection.points[drawn.projection.pieces[k].first];
      Vec3d facing = first ? first->normal : Vec3d{};
      for (SurfaceHit& p : path.points) {
        if (auto now = scene.reattach(p)) {
          if (dot(now->normal, facing) < 0) now->normal = -now->normal;
          now->t = p.t;
          p = *now;
        }
        facing = p.normal;
      }
    }
  } else {
    trace_surface_paths(drawn, scene);
  }
  refit(drawn);
  return moved;
}

double DrawnStroke::surface_length() const {
  double total = 0;
  for (std::size_t k = 0; k < projection.pieces.size(); ++k) {
    if (k < paths.size() && !paths[k].points.empty()) {
      total += paths[k].length();
      continue;
    }
    // No path: the piece's hits, joined straight.
    const StrokePiece& piece = projection.pieces[k];
    const SurfaceHit* previous = nullptr;
    const SurfaceHit* first = nullptr;
    for (std::size_t i = piece.first; i <= piece.last && i < projection.points.size(); ++i) {
      if (!projection.points[i]) continue;
      const SurfaceHit& p = *projection.points[i];
      if (previous) total += sketch::length(p.point - previous->point);
      if (!first) first = &p;
      previous = &p;
    }
    if (closed && first && previous) total += sketch::length(first->point - previous->point);
  }
  return total;
}

}  // namespace sketch
