// SPDX-License-Identifier: BSD-3-Clause
#include "import_stage.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <limits>
#include <set>
#include <sstream>

#include "sketch/annotations/surface_path.h"

namespace sketch::interop {

/// Short text of a number for the report.
std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

namespace {

WorldBounds mesh_bounds(const Scene& scene, int surface) {
  WorldBounds b;
  const BBox box = scene.mesh(surface).bounds();
  if (box.empty()) return b;
  for (int c = 0; c < 8; ++c) {
    const Vec3d corner{(c & 1) ? box.upper.x : box.lower.x, (c & 2) ? box.upper.y : box.lower.y,
                       (c & 4) ? box.upper.z : box.lower.z};
    b.grow(scene.placement(surface).apply_point(corner));
  }
  return b;
}

double diagonal(const WorldBounds& b) {
  return b.empty() ? 0.0 : length(b.upper - b.lower);
}

/// Binds the file's points to the scene and records each in the report.
class Binder {
 public:
  Binder(const Document& document, const Scene& scene, double max_distance, ImportReport& report)
      : document_(document), scene_(scene), max_distance_(max_distance), report_(report) {
    for (int s = 0; s < scene.surface_count(); ++s) {
      const bool mesh = scene.kind(s) == SurfaceKind::mesh;
      sizes_.push_back(mesh ? diagonal(mesh_bounds(scene, s)) : 0.0);
      any_mesh_ = any_mesh_ || mesh;
    }
  }

  /// The point bound: its recorded binding when it still holds, else snapped (flagged and kept
  /// unbound at the file's position when farther than max_distance). `kept` tells which.
  SurfaceHit bind(const FilePoint& p, const FileAnnotation& a, int id, bool& kept) {
    ImportedPoint record;
    record.annotation = id;
    record.label = a.info.label;
    record.index = p.index;
    record.name = p.name;
    record.position = *p.position;
    SurfaceHit hit;
    kept = false;
    if (p.binding && holds(*p.binding, *p.position, a)) {
      hit = *p.binding;
      kept = record.kept_binding = true;
      ++report_.kept;
    } else {
      hit = snap(*p.position, record);
    }
    report_.points.push_back(record);
    return hit;
  }

  /// A region seed: its binding, or snapped; nullopt when too far (the region then takes the
  /// smaller side).
  std::optional<SurfaceHit> bind_seed(const SurfaceHit& seed, const FileAnnotation& a) {
    if (holds(seed, seed.point, a)) return seed;
    ImportedPoint unused;
    SurfaceHit h = snap(seed.point, unused, false);
    if (h.surface == kViewPlane) return std::nullopt;
    return h;
  }

  bool any_mesh() const { return any_mesh_; }

 private:
  bool holds(const SurfaceHit& b, const Vec3d& p, const FileAnnotation& a) const {
    if (b.surface == kViewPlane) return true;  // unbound in the file, and kept so
    if (b.surface < 0 || b.surface >= scene_.surface_count()) return false;
    const double tolerance =
        1e-6 * sizes_[static_cast<std::size_t>(b.surface)] + 1e-9 * std::max(1.0, length(p));
    if (scene_.kind(b.surface) == SurfaceKind::plane) {
      const DrawingPlane& plane = scene_.plane(b.surface);
      return b.surface >= static_cast<int>(document_.meshes.size()) &&
             std::abs(dot(p - plane.point, plane.normal)) <= tolerance * length(plane.normal);
    }
    if (b.surface >= static_cast<int>(document_.meshes.size())) return false;
    const std::string& hash = document_.meshes[static_cast<std::size_t>(b.surface)].hash;
    auto recorded = a.mesh_hashes.find(b.surface);
    if (hash.empty() || recorded == a.mesh_hashes.end() || recorded->second != hash) return false;
    const std::optional<SurfaceHit> now = scene_.reattach(b);
    return now && length(now->point - p) <= tolerance;
  }

  /// `counted`: a control point, in the report's statistics (a region seed is not).
  SurfaceHit snap(const Vec3d& p, ImportedPoint& record, bool counted = true) {
    SurfaceHit unbound;
    unbound.point = p;
    const std::optional<SnappedPoint> s = scene_.snap(p);
    if (!s) return unbound;
    record.residual = s->residual;
    if (counted) {
      residuals_.push_back(s->residual);
      ++report_.snapped;
    }
    if (s->residual > max_distance_) {
      record.flagged = true;
      if (counted) ++report_.flagged;
      return unbound;
    }
    SurfaceHit h = s->hit;
    h.t = 0;
    return h;
  }

 public:
  std::vector<double> residuals_;

 private:
  const Document& document_;
  const Scene& scene_;
  double max_distance_;
  ImportReport& report_;
  std::vector<double> sizes_;
  bool any_mesh_ = false;
};

bool on_mesh(const Scene& scene, const SurfaceHit& h) {
  return h.surface >= 0 && h.surface < scene.surface_count() &&
         scene.kind(h.surface) == SurfaceKind::mesh && h.triangle >= 0;
}

double polyline_length(const std::vector<SurfaceHit>& points) {
  double total = 0;
  for (std::size_t i = 1; i < points.size(); ++i)
    total += length(points[i].point - points[i - 1].point);
  return total;
}

/// The crossing `h` (on an edge or a vertex of its triangle) bound to `into`, a triangle that
/// holds the same edge or vertex, at the same place: a walk run backwards binds each crossing
/// to the triangle it leaves, a path to the one it enters, which is the triangle the backward
/// walk's next point is bound to (across a non-manifold edge too, or a copy of the triangle).
/// Unchanged when `into` is its own triangle or does not hold the point.
SurfaceHit rebound(const Scene& scene, const SurfaceHit& h, std::int64_t into) {
  const TriangleMesh& mesh = scene.mesh(h.surface);
  if (into == h.triangle || into < 0 || static_cast<std::size_t>(into) >= mesh.triangle_count())
    return h;
  const auto& t = mesh.triangles[static_cast<std::size_t>(h.triangle)];
  const auto& u = mesh.triangles[static_cast<std::size_t>(into)];
  const std::array<double, 3> w{1 - h.b1 - h.b2, h.b1, h.b2};
  std::array<double, 3> wn{0, 0, 0};
  for (int c = 0; c < 3; ++c) {
    if (std::abs(w[c]) <= 1e-9) continue;  // off the edge or vertex: need not be in `into`
    bool found = false;
    for (int d = 0; d < 3; ++d)
      if (u[d] == t[c]) {
        wn[d] = w[c];
        found = true;
      }
    if (!found) return h;
  }
  SurfaceHit g = h;
  g.triangle = into;
  const double sum = wn[0] + wn[1] + wn[2];
  g.b1 = wn[1] / sum;
  g.b2 = wn[2] / sum;
  std::optional<SurfaceHit> placed = scene.reattach(g);
  if (!placed) return h;
  placed->t = 0;
  if (dot(placed->normal, h.normal) < 0) placed->normal = -placed->normal;
  return *placed;
}

/// The walk from a to b along the plane through both and their mean normal, whichever way
/// round the section is shorter (a plane meets a closed surface in a loop, with two ways from a
/// to b); nullopt when neither way can be walked.
std::optional<std::vector<SurfaceHit>> walk_shorter(const Scene& scene, const SurfaceHit& a,
                                                    const SurfaceHit& b) {
  const Vec3d nb = dot(a.normal, b.normal) < 0 ? -b.normal : b.normal;
  const Vec3d ab = b.point - a.point;
  const Vec3d n = cross(ab, a.normal + nb);
  if (!(length(n) > 1e-12 * length(ab))) return std::nullopt;
  // A plane crosses each triangle once: a walk never needs more steps than triangles.
  const std::size_t limit = scene.mesh(a.surface).triangle_count() + 2;
  std::optional<std::vector<SurfaceHit>> forward, backward;
  try {
    forward = walk_between(scene, a, b, a.point, n, limit);
  } catch (const PathError&) {
  }
  try {
    backward = walk_between(scene, b, a, b.point, n, limit);
  } catch (const PathError&) {
  }
  if (backward && (!forward || polyline_length(*backward) < polyline_length(*forward))) {
    std::vector<SurfaceHit> steps{a};
    for (std::size_t i = backward->size() - 1; i-- > 1;) {
      const SurfaceHit h = rebound(scene, (*backward)[i], (*backward)[i + 1].triangle);
      if (!(h.point == steps.back().point)) steps.push_back(h);
    }
    steps.push_back(b);
    return steps;
  }
  return forward;
}

/// The polyline through the bound points, walked along the mesh between consecutive ones on
/// the same mesh. Returns the number of joins left straight (walks that failed).
std::size_t walk_polyline(const Scene& scene, const std::vector<SurfaceHit>& points,
                          SurfacePath& path) {
  std::size_t straight = 0;
  for (const SurfaceHit& b : points) {
    if (path.points.empty()) {
      path.points.push_back(b);
      continue;
    }
    const SurfaceHit a = path.points.back();
    const bool same_mesh = on_mesh(scene, a) && on_mesh(scene, b) && a.surface == b.surface;
    if (!same_mesh || a.triangle == b.triangle) {
      if (!same_mesh) ++straight;
      path.points.push_back(b);
      continue;
    }
    if (const auto steps = walk_shorter(scene, a, b)) {
      path.points.insert(path.points.end(), steps->begin() + 1, steps->end());
    } else {
      path.points.push_back(b);
      ++straight;
    }
  }
  return straight;
}

/// Closes a walked path: the join from its last point to its first walked the shorter way.
/// Returns false when that join stays straight.
bool close_walked(const Scene& scene, SurfacePath& path) {
  path.closed = true;
  if (path.points.size() < 2) return true;
  const SurfaceHit a = path.points.back(), b = path.points.front();
  if (!on_mesh(scene, a) || !on_mesh(scene, b) || a.surface != b.surface) return false;
  if (a.triangle == b.triangle || a.point == b.point) return true;
  const auto steps = walk_shorter(scene, a, b);
  if (!steps) return false;
  path.points.insert(path.points.end(), steps->begin() + 1, steps->end() - 1);
  return true;
}

/// Ids: the file's when the document never used them (>= next_id) and unique in the file,
/// else new ones. The kept ones are reserved first, so a new id never takes a kept one.
std::vector<int> assign_ids(Document& document, const std::vector<FileAnnotation>& items) {
  std::vector<int> ids(items.size(), 0);
  std::set<int> seen;
  int highest = 0;
  for (std::size_t i = 0; i < items.size(); ++i) {
    const int id = items[i].info.id;
    if (id >= document.next_id && id < std::numeric_limits<int>::max() && seen.insert(id).second) {
      ids[i] = id;
      highest = std::max(highest, id);
    }
  }
  if (highest >= document.next_id) document.next_id = highest + 1;
  for (int& id : ids)
    if (id == 0) id = document.take_id();
  return ids;
}

void add_categories(Document& document, const FileContents& contents) {
  auto missing = [&](const std::string& name) {
    return !name.empty() && document.category(name) == nullptr;
  };
  for (const Category& c : contents.categories)
    if (missing(c.name)) document.categories.push_back(c);
  for (const FileAnnotation& a : contents.annotations)
    if (missing(a.info.category)) document.categories.push_back(Category{a.info.category, {}, ""});
}

void summarise(ImportReport& report, std::vector<double> residuals) {
  if (residuals.empty()) return;
  std::sort(residuals.begin(), residuals.end());
  report.max_residual = residuals.back();
  const std::size_t n = residuals.size();
  report.median_residual =
      n % 2 ? residuals[n / 2] : 0.5 * (residuals[n / 2 - 1] + residuals[n / 2]);
}

}  // namespace

ImportReport apply_import(Document& document_in, const Scene& scene, const ImportOptions& options,
                          const std::string& file, FileContents contents) {
  ImportReport report;
  report.file = file;
  report.notes = std::move(contents.notes);
  double max_distance = std::numeric_limits<double>::infinity();
  if (options.max_distance) {
    max_distance = *options.max_distance;
  } else {
    WorldBounds all;
    for (int s = 0; s < scene.surface_count(); ++s)
      if (scene.kind(s) == SurfaceKind::mesh) {
        const WorldBounds b = mesh_bounds(scene, s);
        if (!b.empty()) all.grow(b.lower), all.grow(b.upper);
      }
    if (diagonal(all) > 0) max_distance = 0.01 * diagonal(all);
  }
  report.max_distance = max_distance;

  Document document = document_in;  // the import works on a copy: all or nothing
  const std::vector<int> ids = assign_ids(document, contents.annotations);
  add_categories(document, contents);
  Binder binder(document, scene, max_distance, report);
  for (std::size_t i = 0; i < contents.annotations.size(); ++i) {
    FileAnnotation& a = contents.annotations[i];
    a.info.id = ids[i];
    report.ids.push_back(ids[i]);
    std::vector<std::optional<SurfaceHit>> bound;
    bool all_kept = true;
    for (const FilePoint& p : a.points) {
      if (!p.position) {
        ++report.undefined;
        bound.emplace_back();
        continue;
      }
      bool kept = false;
      bound.push_back(binder.bind(p, a, ids[i], kept));
      all_kept = all_kept && kept;
    }
    if (!a.curve) {
      Markup m;
      m.info = a.info;
      m.kind = a.kind;
      m.color = a.color;
      for (std::size_t k = 0; k < a.points.size(); ++k)
        m.points.push_back(ControlPoint{a.points[k].name, bound[k], a.points[k].skipped});
      document.markups.push_back(std::move(m));
      continue;
    }
    SurfaceCurve c;
    c.info = a.info;
    c.origin = a.origin;
    c.color = a.color;
    std::vector<SurfaceHit> hits;
    for (const auto& h : bound)
      if (h) hits.push_back(*h);
    const std::string name =
        "\"" + (a.info.label.empty() ? std::to_string(ids[i]) : a.info.label) + "\"";
    if ((a.own && all_kept) || !options.walk_curves) {
      c.path.points = std::move(hits);
      c.path.closed = a.closed;
    } else {
      const std::size_t straight = walk_polyline(scene, hits, c.path);
      if (a.closed && !close_walked(scene, c.path))
        report.notes.push_back("curve " + name +
                               ": its closing join is straight (it could not be walked)");
      if (straight > 0)
        report.notes.push_back("curve " + name + ": " + std::to_string(straight) +
                               " joins are straight (the points are on different surfaces, "
                               "flagged, or the walk along the mesh failed)");
    }
    if (a.region) {
      c.region = RegionSide{};
      if (a.region->seed) {
        c.region->seed = binder.bind_seed(*a.region->seed, a);
        if (!c.region->seed)
          report.notes.push_back(
              "curve " + name +
              ": its region seed is off the mesh; the region is the smaller side");
      }
    }
    document.curves.push_back(std::move(c));
  }
  if (!binder.any_mesh() && report.points.size() > report.undefined)
    report.notes.push_back("no mesh to snap to: the points are kept unbound");
  summarise(report, binder.residuals_);
  std::swap(document_in, document);
  return report;
}

std::string read_import_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ParseError(path, "cannot open the file");
  std::string text;
  char buffer[1 << 16];
  while (in.read(buffer, sizeof buffer) || in.gcount() > 0) {
    text.append(buffer, static_cast<std::size_t>(in.gcount()));
    if (text.size() > kMaxDocumentBytes)
      throw ParseError(path, "the file is larger than the limit of 1 GiB");
  }
  if (in.bad()) throw ParseError(path, "cannot read the file");
  return text;
}

}  // namespace sketch::interop

namespace sketch {

std::string ImportReport::summary() const {
  using interop::number;
  std::ostringstream out;
  const std::size_t defined = points.size();
  out << ids.size() << (ids.size() == 1 ? " annotation, " : " annotations, ") << defined
      << (defined == 1 ? " point" : " points");
  if (undefined) out << " (+" << undefined << " undefined)";
  out << ": " << snapped << " snapped";
  if (snapped)
    out << " (max residual " << number(max_residual) << ", median " << number(median_residual)
        << ")";
  out << ", " << flagged << " flagged farther than " << number(max_distance) << ", " << kept
      << " bindings read back\n";
  for (const ImportedPoint& p : points)
    if (p.flagged)
      out << "flagged: annotation " << p.annotation << " \"" << p.label << "\" point " << p.index
          << (p.name.empty() ? "" : " \"" + p.name + "\"") << " is " << number(*p.residual)
          << " from the surface; kept unbound at " << number(p.position.x) << " "
          << number(p.position.y) << " " << number(p.position.z) << "\n";
  for (const std::string& n : notes)
    out << "note: " << n << "\n";
  return out.str();
}

}  // namespace sketch
