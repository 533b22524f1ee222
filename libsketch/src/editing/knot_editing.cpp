// SPDX-License-Identifier: BSD-3-Clause
#include "sketch/editing/knot_editing.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "sketch/geodesics/mesh_point.h"
#include "sketch/geodesics/surface_join.h"

namespace sketch {

namespace {

/// First segment of each piece, and one past its last.
std::pair<std::size_t, std::size_t> piece_range(const Curve3D& curve, std::size_t piece) {
  std::size_t first = 0;
  for (std::size_t p = 0; p < piece; ++p)
    first += curve.piece_segments[p];
  return {first, first + curve.piece_segments[piece]};
}

void check_pieces(const DrawnStroke& stroke) {
  if (stroke.curve.piece_segments.size() != stroke.paths.size())
    throw EditError("the curve has " + std::to_string(stroke.curve.piece_segments.size()) +
                    " pieces but " + std::to_string(stroke.paths.size()) +
                    " surface paths: a piece too short to fit cannot be edited");
}

/// The surface piece `piece` lies on, and a point of it there (for a plane's normal).
const SurfaceHit* piece_surface(const DrawnStroke& stroke, std::size_t piece) {
  if (piece < stroke.paths.size() && !stroke.paths[piece].points.empty())
    return &stroke.paths[piece].points.front();
  if (piece < stroke.projection.pieces.size()) {
    const StrokePiece& p = stroke.projection.pieces[piece];
    for (std::size_t i = p.first; i <= p.last && i < stroke.projection.points.size(); ++i)
      if (stroke.projection.points[i]) return &*stroke.projection.points[i];
  }
  return nullptr;
}

/// `samples` moved onto mesh `surface` one by one (snap-to-surface) and joined over it:
/// consecutive points by the walk in the plane of their normals, which stays near them, or
/// where that fails by the edge path between them pulled straight.
SurfacePath onto_mesh(const Scene& scene, int surface, const SurfacePath& samples) {
  SnapOptions only;
  only.filter.only = {surface};
  std::vector<SurfaceHit> snapped;
  for (const SurfaceHit& h : samples.points) {
    const auto s = scene.snap(h.point, only);
    if (!s) throw EditError("a point of the edited curve has no point of its mesh near it");
    snapped.push_back(s->hit);
  }
  if (samples.closed) snapped.push_back(snapped.front());
  SurfacePath out;
  out.points.push_back(snapped.front());
  const TriangleMesh& mesh = scene.mesh(surface);
  for (std::size_t i = 1; i < snapped.size(); ++i) {
    if (snapped[i].triangle == snapped[i - 1].triangle) {
      out.points.push_back(snapped[i]);
      continue;
    }
    std::optional<std::vector<SurfaceHit>> walked =
        walk_along_normals(scene, snapped[i - 1], snapped[i]);
    if (!walked) {
      try {
        const MeshPath joined =
            join_over_surface(scene, surface, std::span(&snapped[i - 1], 2), true);
        walked.emplace();
        for (const MeshPoint& p : joined.points)
          walked->push_back(world_hit(mesh, p, scene.placement(surface), surface));
      } catch (const PathError& e) {
        throw EditError(std::string("the edited curve cannot be brought onto its mesh: ") +
                        e.what());
      }
    }
    out.points.insert(out.points.end(), walked->begin() + 1, walked->end());
  }
  if (samples.closed) {
    out.points.pop_back();  // the first point again: closed says so
    out.closed = true;
  }
  return out;
}

}  // namespace

std::vector<Knot> knots(const DrawnStroke& stroke) {
  const Curve3D& curve = stroke.curve;
  std::vector<Knot> out;
  for (std::size_t piece = 0; piece < curve.piece_segments.size(); ++piece) {
    const auto [first, last] = piece_range(curve, piece);
    if (first >= last || last > curve.segments.size()) continue;
    for (std::size_t s = first; s < last; ++s)
      out.push_back({piece, s, false, curve.segments[s].curve.p[0]});
    if (!stroke.closed) out.push_back({piece, last - 1, true, curve.segments[last - 1].curve.p[3]});
  }
  return out;
}

std::optional<std::size_t> knot_under_pointer(const DrawnStroke& stroke, const Camera& view,
                                              double x, double y, double radius_px) {
  std::optional<std::size_t> best;
  double best_d = radius_px;
  const std::vector<Knot> all = knots(stroke);
  for (std::size_t k = 0; k < all.size(); ++k) {
    const Vec3d d = view.to_display(all[k].position);
    if (!(d.z > 0)) continue;  // behind the eye
    const double r = std::hypot(d.x - x, d.y - y);
    if (r < best_d) {
      best_d = r;
      best = k;
    }
  }
  return best;
}

SurfacePath path_from_curve(const DrawnStroke& stroke, const Scene& scene, std::size_t piece) {
  check_pieces(stroke);
  const Curve3D& curve = stroke.curve;
  if (piece >= curve.piece_segments.size())
    throw EditError("the curve has no piece " + std::to_string(piece + 1));
  const SurfaceHit* on = piece_surface(stroke, piece);
  if (!on) throw EditError("piece " + std::to_string(piece + 1) + " has no placed point");
  const auto [first, last] = piece_range(curve, piece);
  SurfacePath points;
  for (std::size_t s = first; s < last; ++s) {
    const CubicBezier& b = curve.segments[s].curve;
    const double length = b.length();
    const double step = curve.spacing > 0 ? curve.spacing : length / 16;
    const int n = std::clamp(static_cast<int>(std::ceil(length / std::max(step, 1e-300))), 4, 64);
    for (int i = s == first ? 0 : 1; i <= n; ++i) {
      SurfaceHit h = *on;
      h.point = b.at(static_cast<double>(i) / n);
      h.triangle = -1;
      h.b1 = h.b2 = 0;
      h.t = 0;
      points.points.push_back(h);
    }
  }
  if (stroke.closed && points.points.size() > 1) {
    points.points.pop_back();  // the closing segment ends where the curve began
    points.closed = true;
  }
  const bool mesh = on->surface >= 0 && on->surface < scene.surface_count() &&
                    scene.kind(on->surface) == SurfaceKind::mesh;
  if (!mesh) return points;  // a plane's curve stays in its plane, a free one in space
  return onto_mesh(scene, on->surface, points);
}

void move_knot(DrawnStroke& stroke, const Scene& scene, std::size_t k, const SurfaceHit& to) {
  check_pieces(stroke);
  const std::vector<Knot> all = knots(stroke);
  if (k >= all.size())
    throw EditError("the curve has " + std::to_string(all.size()) + " knots (0 to " +
                    std::to_string(all.size() - 1) + "), not " + std::to_string(k));
  const Knot& knot = all[k];
  const SurfaceHit* on = piece_surface(stroke, knot.piece);
  if (on && on->surface != to.surface)
    throw EditError("knot " + std::to_string(k) + " is on surface " + std::to_string(on->surface) +
                    "; it cannot move to surface " + std::to_string(to.surface));
  DrawnStroke edited = stroke;
  std::vector<FittedSegment>& segments = edited.curve.segments;
  const Vec3d offset = to.point - knot.position;
  const auto [first, last] = piece_range(edited.curve, knot.piece);
  // The segment the knot starts (its start and first handle) and the one it ends (its end and
  // last handle); at a closed curve's first knot, the closing segment ends there.
  auto move_start = [&](std::size_t s) {
    segments[s].curve.p[0] = to.point;
    segments[s].curve.p[1] += offset;
  };
  auto move_end = [&](std::size_t s) {
    segments[s].curve.p[3] = to.point;
    segments[s].curve.p[2] += offset;
  };
  if (knot.end) {
    move_end(knot.segment);
  } else {
    move_start(knot.segment);
    if (knot.segment > first)
      move_end(knot.segment - 1);
    else if (edited.closed)
      move_end(last - 1);
  }
  edited.edited = true;
  edited.paths[knot.piece] = path_from_curve(edited, scene, knot.piece);
  stroke = std::move(edited);
}

}  // namespace sketch
