// SPDX-License-Identifier: BSD-3-Clause
#include "sketch/annotations/transfer.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "sketch/annotations/surface_path.h"
#include "sketch/geometry/bbox.h"
#include "sketch/mesh/content_hash.h"

namespace sketch {

const char* transfer_outcome_text(TransferOutcome outcome) {
  switch (outcome) {
    case TransferOutcome::moved:
      return "moved";
    case TransferOutcome::too_far:
      return "farther than the maximum distance";
    case TransferOutcome::normal_flips:
      return "normal differs by more than the maximum";
  }
  return "?";
}

std::string TransferReport::summary_line() const {
  char buf[160];
  std::snprintf(buf, sizeof buf, "transferred %zu, flagged %zu, residual median %.6g max %.6g",
                transferred, flagged, median_residual, max_residual);
  return buf;
}

namespace {

Vec3d unit_or(const Vec3d& v, const Vec3d& fallback) {
  const double l = length(v);
  return l > 0 && std::isfinite(l) ? v / l : fallback;
}

double angle_deg(const Vec3d& a, const Vec3d& b) {
  const double c = std::clamp(dot(a, b), -1.0, 1.0);
  return std::acos(c) * 180.0 / std::numbers::pi;
}

double world_diagonal(const Scene& scene, int surface) {
  const BBox box = scene.mesh(surface).bounds();
  if (box.empty()) return 0;
  WorldBounds b;
  for (int c = 0; c < 8; ++c)
    b.grow(scene.placement(surface).apply_point({(c & 1) ? box.upper.x : box.lower.x,
                                                 (c & 2) ? box.upper.y : box.lower.y,
                                                 (c & 4) ? box.upper.z : box.lower.z}));
  return length(b.upper - b.lower);
}

/// A point being moved: in the target scene's numbering while on the new mesh.
struct Moved {
  SurfaceHit hit;
  bool on_new = false;
};

class Transfer {
 public:
  Transfer(int surface, const Scene* source, const Scene& target, int to_surface,
           const TransferOptions& options, double max_distance, TransferReport& report)
      : surface_(surface),
        source_(source),
        target_(target),
        to_(to_surface),
        options_(options),
        max_distance_(max_distance),
        report_(report),
        scale_(std::cbrt(std::abs(options.transform.determinant()))) {}

  /// A point of any surface of the document, mapped and (on the old mesh) snapped. When
  /// `record` is given, the point is reported (and counted) under it.
  Moved move(const SurfaceHit& h, TransferredPoint* record) {
    Moved m;
    m.hit = h;
    m.hit.point = options_.transform.apply_point(h.point);
    m.hit.normal = unit_or(options_.transform.apply_normal(h.normal), h.normal);
    if (h.surface != surface_) return m;  // other surfaces move with the world

    // The old normal by the triangle's winding when the old mesh is at hand.
    std::optional<Vec3d> old_winding;
    if (source_)
      if (const std::optional<SurfaceHit> old = source_->reattach(h))
        old_winding = unit_or(options_.transform.apply_normal(old->normal), m.hit.normal);
    const Vec3d guide = old_winding ? *old_winding : m.hit.normal;

    SnapOptions snap;
    snap.max_distance = max_distance_;
    snap.filter = SurfaceFilter{true, false, {to_}};
    snap.normal = guide;
    snap.max_normal_angle_deg = options_.max_normal_angle_deg;
    std::optional<SnappedPoint> s = target_.snap(m.hit.point, snap);
    TransferOutcome outcome = TransferOutcome::moved;
    double angle = 0;
    if (s) angle = normal_angle(s->hit, guide, old_winding.has_value());
    if (s && angle > options_.max_normal_angle_deg) {
      // A scan's doubled face (the same three vertices, the other winding) ties with the
      // one facing the right way: take that one.
      if (std::optional<SurfaceHit> copy = agreeing_copy(s->hit, guide, old_winding.has_value())) {
        s->hit = *copy;
        angle = normal_angle(s->hit, guide, old_winding.has_value());
      }
    }
    if (!s || angle > options_.max_normal_angle_deg) {
      // Why not: the nearest place at any distance and with any normal, for the report.
      snap.normal = Vec3d{};
      snap.max_distance = std::numeric_limits<double>::infinity();
      s = target_.snap(m.hit.point, snap);
      if (s) angle = normal_angle(s->hit, guide, old_winding.has_value());
      outcome = s && s->residual <= max_distance_ ? TransferOutcome::normal_flips
                                                  : TransferOutcome::too_far;
    }
    if (record) {
      record->outcome = outcome;
      record->from = m.hit.point;
      record->to = m.hit.point;
      if (s) {
        record->residual = s->residual;
        record->normal_angle_deg = angle;
      }
    }
    if (outcome != TransferOutcome::moved) {
      m.hit = SurfaceHit{kViewPlane, -1, 0, 0, 0, m.hit.point, m.hit.normal};
      if (record) {
        ++report_.flagged;
        report_.points.push_back(*record);
      }
      return m;
    }
    SurfaceHit hit = s->hit;
    hit.t = 0;
    if (dot(hit.normal, m.hit.normal) < 0) hit.normal = -hit.normal;  // keep the old facing
    m.hit = hit;
    m.on_new = true;
    if (record) {
      record->to = hit.point;
      ++report_.transferred;
      residuals_.push_back(s->residual);
      report_.points.push_back(*record);
    }
    return m;
  }

  /// A point not reported (path points of strokes, region seeds).
  Moved move(const SurfaceHit& h) { return move(h, nullptr); }

  /// The polyline through the points, joined on the new mesh by walks where consecutive points
  /// lie on different triangles. `strict`: nullopt when a join cannot be walked; otherwise such
  /// a join stays straight and is counted.
  std::optional<SurfacePath> join(const std::vector<Moved>& points, bool closed, bool strict) {
    std::vector<Moved> out;
    std::size_t straight = 0;
    // Appends the walk from out.back() to b (without either end); false when it cannot be
    // walked and `strict`.
    const auto walk_to = [&](const Moved& b) {
      const Moved a = out.back();
      if (!a.on_new || !b.on_new || a.hit.triangle == b.hit.triangle) return true;
      if (auto steps = walk(a.hit, b.hit)) {
        for (std::size_t i = 1; i + 1 < steps->size(); ++i)
          out.push_back({(*steps)[i], true});
        return true;
      }
      ++straight;
      return !strict;
    };
    for (const Moved& b : points) {
      if (!out.empty() && !walk_to(b)) return std::nullopt;
      out.push_back(b);
    }
    if (closed && out.size() > 1) {
      const Moved first = out.front();  // a copy: walk_to appends to `out`
      if (!walk_to(first)) return std::nullopt;
    }
    report_.straight_joins += straight;
    SurfacePath path;
    path.closed = closed;
    for (Moved& m : out) {
      if (m.on_new) m.hit.surface = surface_;  // back to the document's numbering
      path.points.push_back(m.hit);
    }
    return path;
  }

  void markup(Markup& markup) {
    for (std::size_t i = 0; i < markup.points.size(); ++i) {
      std::optional<SurfaceHit>& p = markup.points[i].position;
      if (!p) continue;
      TransferredPoint r = record(markup.info, markup_kind_name(markup.kind), i);
      *p = document_hit(move(*p, &r));
    }
  }

  void curve(SurfaceCurve& curve) {
    std::vector<Moved> points;
    for (std::size_t i = 0; i < curve.path.points.size(); ++i) {
      TransferredPoint r = record(curve.info, "curve", i);
      points.push_back(move(curve.path.points[i], &r));
    }
    curve.path = *join(points, curve.path.closed, false);
    region(curve.region);
  }

  void stroke(DrawnStroke& drawn) {
    std::vector<Moved> samples(drawn.projection.points.size());
    for (std::size_t i = 0; i < samples.size(); ++i) {
      const std::optional<SurfaceHit>& p = drawn.projection.points[i];
      if (!p) continue;
      TransferredPoint r = record(drawn.info, "stroke", i);
      samples[i] = move(*p, &r);
      drawn.projection.points[i] = document_hit(samples[i]);
    }
    for (std::size_t k = 0; k < drawn.paths.size(); ++k) {
      SurfacePath& path = drawn.paths[k];
      std::optional<SurfacePath> moved;
      if (!path.points.empty()) {
        std::vector<Moved> points;
        bool lost = false;
        for (const SurfaceHit& h : path.points) {
          points.push_back(move(h));
          lost = lost || (h.surface == surface_ && !points.back().on_new);
        }
        if (!lost) moved = join(points, path.closed, true);
      }
      if (!moved && k < drawn.projection.pieces.size()) {  // rebuilt from the samples
        const StrokePiece& piece = drawn.projection.pieces[k];
        std::vector<Moved> points;
        for (std::size_t i = piece.first; i <= piece.last && i < samples.size(); ++i)
          points.push_back(samples[i]);
        moved = join(points, path.closed, true);
        if (moved) ++report_.rebuilt_paths;
      }
      if (!moved) {
        ++report_.dropped_paths;
        moved = SurfacePath{{}, path.closed};
      }
      path = *moved;
    }
    Camera& c = drawn.stroke.camera;
    c.position = options_.transform.apply_point(c.position);
    c.focal_point = options_.transform.apply_point(c.focal_point);
    c.view_up = unit_or(options_.transform.apply_vector(c.view_up), c.view_up);
    c.parallel_scale *= scale_;
    drawn.width *= scale_;
    region(drawn.region);
    refit(drawn);
  }

  std::vector<double> residuals_;

 private:
  double normal_angle(const SurfaceHit& hit, const Vec3d& guide, bool winding) const {
    const std::optional<SurfaceHit> now = target_.reattach(hit);
    const Vec3d n = unit_or(now ? now->normal : hit.normal, hit.normal);
    return winding ? angle_deg(n, guide) : angle_deg(n, dot(n, guide) < 0 ? -guide : guide);
  }

  /// The hit moved onto a copy of its triangle (the same three vertex indices) whose normal
  /// is within the maximum angle of `guide`; nullopt when there is none.
  std::optional<SurfaceHit> agreeing_copy(const SurfaceHit& hit, const Vec3d& guide, bool winding) {
    const TriangleMesh& mesh = target_.mesh(to_);
    if (copies_.empty()) {  // built on first need: triangles by their sorted vertices
      copies_.reserve(mesh.triangles.size());
      for (std::size_t k = 0; k < mesh.triangles.size(); ++k)
        copies_.push_back({sorted(mesh.triangles[k]), k});
      std::sort(copies_.begin(), copies_.end());
    }
    const auto& t = mesh.triangles[static_cast<std::size_t>(hit.triangle)];
    const std::array<double, 3> w{1 - hit.b1 - hit.b2, hit.b1, hit.b2};
    const std::array<std::uint32_t, 3> key = sorted(t);
    auto it = std::lower_bound(copies_.begin(), copies_.end(),
                               std::pair<std::array<std::uint32_t, 3>, std::size_t>{key, 0});
    for (; it != copies_.end() && it->first == key; ++it) {
      if (static_cast<std::int64_t>(it->second) == hit.triangle) continue;
      const auto& u = mesh.triangles[it->second];
      std::array<double, 3> wn{0, 0, 0};
      for (int c = 0; c < 3; ++c)
        for (int d = 0; d < 3; ++d)
          if (u[static_cast<std::size_t>(d)] == t[static_cast<std::size_t>(c)])
            wn[static_cast<std::size_t>(d)] = w[static_cast<std::size_t>(c)];
      SurfaceHit g = hit;
      g.triangle = static_cast<std::int64_t>(it->second);
      g.b1 = wn[1];
      g.b2 = wn[2];
      if (normal_angle(g, guide, winding) > options_.max_normal_angle_deg) continue;
      std::optional<SurfaceHit> placed = target_.reattach(g);
      if (!placed) continue;
      placed->t = 0;
      return placed;
    }
    return std::nullopt;
  }

  static std::array<std::uint32_t, 3> sorted(std::array<std::uint32_t, 3> t) {
    std::sort(t.begin(), t.end());
    return t;
  }

  static TransferredPoint record(const AnnotationInfo& info, const char* kind, std::size_t i) {
    TransferredPoint r;
    r.annotation = info.id;
    r.label = info.label;
    r.kind = kind;
    r.index = i;
    return r;
  }

  SurfaceHit document_hit(Moved m) const {
    if (m.on_new) m.hit.surface = surface_;
    return m.hit;
  }

  void region(std::optional<RegionSide>& side) {
    if (!side || !side->seed) return;
    const Moved m = move(*side->seed);
    if (side->seed->surface == surface_ && !m.on_new)
      side->seed.reset();
    else
      side->seed = document_hit(m);
  }

  /// The walk from a to b on the new mesh in the plane through both and their mean normal.
  std::optional<std::vector<SurfaceHit>> walk(const SurfaceHit& a, const SurfaceHit& b) const {
    return walk_along_normals(target_, a, b);
  }

  int surface_;
  const Scene* source_;
  const Scene& target_;
  int to_;
  const TransferOptions& options_;
  double max_distance_;
  TransferReport& report_;
  double scale_;
  std::vector<std::pair<std::array<std::uint32_t, 3>, std::size_t>> copies_;
};

bool on(const std::optional<SurfaceHit>& h, int surface) {
  return h && h->surface == surface;
}

bool touches(const DrawnStroke& s, int surface) {
  for (const auto& p : s.projection.points)
    if (on(p, surface)) return true;
  for (const SurfacePath& path : s.paths)
    for (const SurfaceHit& h : path.points)
      if (h.surface == surface) return true;
  return s.region && on(s.region->seed, surface);
}

bool touches(const SurfaceCurve& c, int surface) {
  for (const SurfaceHit& h : c.path.points)
    if (h.surface == surface) return true;
  return c.region && on(c.region->seed, surface);
}

bool touches(const Markup& m, int surface) {
  for (const ControlPoint& p : m.points)
    if (on(p.position, surface)) return true;
  return false;
}

}  // namespace

TransferReport transfer_document(Document& document, int surface, const Scene* source_scene,
                                 const Scene& target_scene, int to_surface,
                                 const TransferOptions& options) {
  if (surface < 0 || surface >= static_cast<int>(document.meshes.size()))
    throw std::invalid_argument("the document has no mesh " + std::to_string(surface));
  if (to_surface < 0 || to_surface >= target_scene.surface_count() ||
      target_scene.kind(to_surface) != SurfaceKind::mesh)
    throw std::invalid_argument("the target scene has no mesh " + std::to_string(to_surface));
  if (source_scene && (surface >= source_scene->surface_count() ||
                       source_scene->kind(surface) != SurfaceKind::mesh))
    throw std::invalid_argument("the source scene has no mesh " + std::to_string(surface));
  options.transform.inverse();  // throws std::invalid_argument when singular
  if (!(options.max_normal_angle_deg >= 0))
    throw std::invalid_argument("the maximum normal angle must not be negative");

  TransferReport report;
  report.max_distance = options.max_distance ? *options.max_distance
                                             : 0.01 * world_diagonal(target_scene, to_surface);
  Document doc = document;  // all or nothing
  Transfer t(surface, source_scene, target_scene, to_surface, options, report.max_distance, report);
  // With no registration, what is not on the old mesh stays exactly as it was.
  const bool moves_world = !options.transform.is_identity();
  for (DrawnStroke& s : doc.strokes)
    if (moves_world || touches(s, surface)) t.stroke(s);
  for (SurfaceCurve& c : doc.curves)
    if (moves_world || touches(c, surface)) t.curve(c);
  for (Markup& m : doc.markups)
    if (moves_world || touches(m, surface)) t.markup(m);

  const AffineTransform& T = options.transform;
  const double scale = std::cbrt(std::abs(T.determinant()));
  for (std::size_t i = 0; i < doc.meshes.size(); ++i)
    if (static_cast<int>(i) != surface) doc.meshes[i].transform = T * doc.meshes[i].transform;
  for (DocumentPlane& p : doc.planes) {
    DrawingPlane& q = p.plane;
    q.point = T.apply_point(q.point);
    q.normal = unit_or(T.apply_normal(q.normal), q.normal);
    q.u_axis = T.apply_vector(q.u_axis);
    q.half_width *= scale;
    q.half_height *= scale;
  }
  DocumentMesh& mesh = doc.meshes[static_cast<std::size_t>(surface)];
  mesh.transform = target_scene.transform(to_surface);
  if (!options.mesh_path.empty()) {
    mesh.hash = file_content_hash(options.mesh_path.string());
    mesh.path = options.mesh_path;
  } else {
    mesh.hash.clear();
  }

  std::vector<double> r = t.residuals_;
  std::sort(r.begin(), r.end());
  if (!r.empty()) {
    const std::size_t n = r.size();
    report.max_residual = r.back();
    report.median_residual = n % 2 ? r[n / 2] : 0.5 * (r[n / 2 - 1] + r[n / 2]);
  }
  document = std::move(doc);
  return report;
}

}  // namespace sketch
