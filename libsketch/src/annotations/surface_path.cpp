// SPDX-License-Identifier: BSD-3-Clause
// Bound surface polylines: a drawn stroke's hits joined along the surface, each pair by the
// walk across the section swept by their two sample rays (surface_path_walk.cpp), and the
// closing walk back to the start.
#include "sketch/annotations/surface_path.h"

#include <algorithm>
#include <optional>
#include <string>
#include <vector>

#include "surface_path_walk.h"

namespace sketch {
namespace {

using path_walk::on_mesh;
using path_walk::OpenEdges;
using path_walk::Sweep;

/// The walk first stays in `sweeps[0]`; when no way gets through, it tries the next.
struct Cut {
  Vec3d normal;
  std::vector<Sweep> sweeps;
};

/// `first`, then, for a fold of the surface that pokes out of it near a point (scans have
/// them), `first` with the points as far from the segment a-b as they are apart or as two of
/// the triangles they are on are large.
std::vector<Sweep> with_fallback(const Scene& scene, Sweep first, const SurfaceHit& a,
                                 const SurfaceHit& b) {
  const double reach = std::max(
      length(b.point - a.point),
      2 * std::max(path_walk::triangle_size(scene, a), path_walk::triangle_size(scene, b)));
  Sweep wider = first.widened(reach);
  std::vector<Sweep> sweeps;
  sweeps.push_back(std::move(first));
  if (wider.reach > sweeps.front().reach) sweeps.push_back(std::move(wider));
  return sweeps;
}

/// The cut between two points: the plane through a, b and the eye, within the wedge of the
/// rays through them (for a parallel camera, the plane through both along the view direction,
/// within the strip between those lines); without a camera, or where that plane is
/// degenerate, the plane through both holding their mean normal, within the segment's
/// neighbourhood. Each with the fallback above.
std::optional<Cut> cut_between(const Scene& scene, const SurfaceHit& a, const SurfaceHit& b,
                               const Camera* camera) {
  const Vec3d ab = b.point - a.point;
  if (camera) {
    Vec3d p, q;
    if (camera->parallel_projection) {
      p = ab;
      q = camera->frame().w;
    } else {
      p = a.point - camera->position;
      q = b.point - camera->position;
    }
    const Vec3d n = cross(p, q);
    if (length(n) > 1e-12 * length(p) * length(q)) {
      Sweep wedge = Sweep::between_rays(a.point, b.point, *camera);
      if (wedge.lines == 2) return Cut{n, with_fallback(scene, std::move(wedge), a, b)};
    }
  }
  const Vec3d m = a.normal + b.normal;
  const Vec3d n = cross(ab, m);
  if (length(n) > 1e-12 * length(ab) * length(m))
    return Cut{n, with_fallback(scene, Sweep::around_segment(a.point, b.point), a, b)};
  return std::nullopt;
}

std::string between_samples(std::size_t i, std::size_t j) {
  return "between samples " + std::to_string(i) + " and " + std::to_string(j);
}

}  // namespace

double SurfacePath::length() const {
  double total = 0;
  for (std::size_t i = 1; i < points.size(); ++i)
    total += sketch::length(points[i].point - points[i - 1].point);
  if (closed && points.size() > 1)
    total += sketch::length(points.front().point - points.back().point);
  return total;
}

std::optional<std::vector<SurfaceHit>> walk_along_normals(const Scene& scene, const SurfaceHit& a,
                                                          const SurfaceHit& b) {
  const Vec3d ab = b.point - a.point;
  if (!(length(ab) > 0)) return std::vector<SurfaceHit>{a, b};  // one place, two triangles
  const Vec3d nb = dot(a.normal, b.normal) < 0 ? -b.normal : b.normal;
  const Vec3d n = cross(ab, a.normal + nb);
  if (!(length(n) > 1e-12 * length(ab))) return std::nullopt;
  try {
    return walk_between(scene, a, b, a.point, n, scene.mesh(a.surface).triangle_count() + 2);
  } catch (const PathError&) {
    return std::nullopt;
  }
}

std::vector<SurfaceHit> walk_between(const Scene& scene, const SurfaceHit& from,
                                     const SurfaceHit& to, const Vec3d& cut_point,
                                     const Vec3d& cut_normal, std::size_t max_triangles) {
  OpenEdges open_edges;
  const std::vector<Sweep> sweeps =
      with_fallback(scene, Sweep::around_segment(from.point, to.point), from, to);
  return path_walk::walk_cut(scene, from, to, cut_point, cut_normal, sweeps, max_triangles,
                             "between the two points", open_edges);
}

std::vector<SurfaceHit> walk_swept(const Scene& scene, const SurfaceHit& from, const SurfaceHit& to,
                                   const Camera& camera, std::size_t max_triangles) {
  const std::string where = "between the two points";
  const std::optional<Cut> cut = cut_between(scene, from, to, &camera);
  if (!cut && from.triangle != to.triangle) throw PathError("no cut plane " + where);
  OpenEdges open_edges;
  const std::vector<Sweep> any{Sweep{}};  // from and to share a triangle: nothing is walked
  return path_walk::walk_cut(scene, from, to, from.point, cut ? cut->normal : Vec3d{0, 0, 1},
                             cut ? cut->sweeps : any, max_triangles, where, open_edges);
}

SurfacePath trace_piece(const Scene& scene, const ProjectedStroke& projection,
                        const StrokePiece& piece, const Camera& camera) {
  SurfacePath path;
  OpenEdges open_edges;  // found once for the whole piece, when a walk first needs them
  std::size_t previous = 0;
  for (std::size_t i = piece.first; i <= piece.last && i < projection.points.size(); ++i) {
    if (!projection.points[i]) continue;
    SurfaceHit hit = *projection.points[i];
    hit.t = 0;
    if (path.points.empty()) {
      path.points.push_back(hit);
      previous = i;
      continue;
    }
    const SurfaceHit& a = path.points.back();
    const bool walked = on_mesh(scene, a) && on_mesh(scene, hit) && a.surface == hit.surface &&
                        a.triangle != hit.triangle && !(a.point == hit.point);
    if (!walked) {
      path.points.push_back(hit);
      previous = i;
      continue;
    }
    const std::string where = between_samples(previous, i);
    const std::optional<Cut> cut = cut_between(scene, a, hit, &camera);
    if (!cut) throw PathError("no cut plane " + where);
    std::vector<SurfaceHit> steps = path_walk::walk_cut(scene, a, hit, a.point, cut->normal,
                                                        cut->sweeps, 100000, where, open_edges);
    path.points.insert(path.points.end(), steps.begin() + 1, steps.end());
    previous = i;
  }
  return path;
}

void close_path(const Scene& scene, SurfacePath& path) {
  const std::string where = "between the path's last and first points";
  if (path.points.size() < 2) throw PathError("a path needs two points to be closed");
  const SurfaceHit& last = path.points.back();
  const SurfaceHit& first = path.points.front();
  if (on_mesh(scene, last) && on_mesh(scene, first) && last.surface == first.surface &&
      last.triangle != first.triangle && !(last.point == first.point)) {
    const std::optional<Cut> cut = cut_between(scene, last, first, nullptr);
    if (!cut) throw PathError("no cut plane " + where);
    OpenEdges open_edges;
    std::vector<SurfaceHit> steps = path_walk::walk_cut(scene, last, first, last.point, cut->normal,
                                                        cut->sweeps, 100000, where, open_edges);
    path.points.insert(path.points.end(), steps.begin() + 1, steps.end() - 1);
  }
  path.closed = true;
}

}  // namespace sketch
