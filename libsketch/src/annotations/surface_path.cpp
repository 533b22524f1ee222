// SPDX-License-Identifier: BSD-3-Clause
// Walking a cut plane across a mesh. Each vertex is on the plane's positive side when its
// signed distance is >= 0, negative otherwise: a vertex exactly on the plane is taken as just
// off it (on the positive side). Every vertex gets the same side in every triangle (the same
// arithmetic on the same position), so the walk enters a triangle through an edge with ends on
// opposite sides and always finds exactly one other such edge to leave through: it never has
// to decide which way to go at a vertex. Where the plane passes exactly through a vertex, the
// crossings there land on the vertex itself (the edge parameter is 0 or 1), once for each
// triangle of its fan the walk steps through.
#include "sketch/annotations/surface_path.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <optional>
#include <string>

namespace sketch {
namespace {

constexpr std::uint32_t kNone = MeshAdjacency::kNoTriangle;
/// A barycentric at most this small puts a point on its triangle's edge (or vertex): the
/// triangles across it hold the point too, and the walk may start or end in them.
constexpr double kOnEdge = 1e-9;
/// Most triangles searched around a vertex for where a walk starts or ends.
constexpr std::size_t kMaxFan = 256;

bool on_mesh(const Scene& scene, const SurfaceHit& hit) {
  return hit.surface >= 0 && hit.surface < scene.surface_count() &&
         scene.kind(hit.surface) == SurfaceKind::mesh && hit.triangle >= 0;
}

class Walker {
 public:
  Walker(const Scene& scene, int surface, const Vec3d& cut_point, const Vec3d& cut_normal)
      : scene_(scene),
        surface_(surface),
        mesh_(scene.mesh(surface)),
        placement_(scene.placement(surface)),
        adjacency_(scene.adjacency(surface)),
        point_(cut_point),
        normal_(cut_normal / length(cut_normal)) {}

  std::vector<SurfaceHit> walk(const SurfaceHit& from, const SurfaceHit& to,
                               std::size_t max_triangles, const std::string& where) const;

 private:
  struct Sides {
    std::array<double, 3> d;  ///< signed distances of the corners to the plane
    std::array<bool, 3> positive;
    bool straddles() const { return positive[0] != positive[1] || positive[1] != positive[2]; }
    bool crossed(int e) const { return positive[e] != positive[(e + 1) % 3]; }
    /// Where the plane crosses edge e (a crossed edge), from corner e (0) to corner e+1 (1).
    double parameter(int e) const { return d[e] / (d[e] - d[(e + 1) % 3]); }
  };

  Sides sides(std::uint32_t triangle) const {
    Sides s;
    const auto& t = mesh_.triangles[triangle];
    for (int c = 0; c < 3; ++c) {
      s.d[c] = dot(placement_.apply_point(Vec3d(mesh_.positions[t[c]])) - point_, normal_);
      s.positive[c] = s.d[c] >= 0;
    }
    return s;
  }
  /// The point at `s` along edge e of the triangle (one barycentric exactly 0), facing like
  /// `facing`.
  SurfaceHit crossing(std::uint32_t triangle, int e, double s, const Vec3d& facing) const;
  /// One way along the cut from `from`: where it is, and what it has walked.
  struct Way {
    enum State { walking, arrived, failed } state = walking;
    std::uint32_t current = 0;
    int exit = -1;
    Sides here{};  ///< of `current`
    std::vector<SurfaceHit> out;
    double length = 0;
    std::size_t steps = 0;
    std::string error;
  };
  /// Crosses `w.exit` into the next triangle (arriving when it holds `to`).
  void step(Way& w, const std::function<bool(std::uint32_t)>& is_end, const SurfaceHit& to,
            std::size_t max_triangles, const std::string& where) const;
  /// Appends `to`, reached in triangle `last` (preceded by itself bound to `last` when that is
  /// not its own triangle).
  void finish(std::vector<SurfaceHit>& out, std::uint32_t last, const SurfaceHit& to) const;
  /// The triangles holding `hit`: its own, and those across the edge or around the vertex it
  /// lies on. Empty when the hit names no usable triangle of the mesh.
  std::vector<std::uint32_t> holding(const SurfaceHit& hit) const;

  const Scene& scene_;
  int surface_;
  const TriangleMesh& mesh_;
  const AffineTransform& placement_;
  const MeshAdjacency& adjacency_;
  Vec3d point_, normal_;
};

SurfaceHit Walker::crossing(std::uint32_t triangle, int e, double s, const Vec3d& facing) const {
  SurfaceHit h;
  h.surface = surface_;
  h.triangle = triangle;
  // mesh_point computes the first barycentric as (1 - b1) - b2: for edge 1 it is exactly 0.
  switch (e) {
    case 0:  // corners 0 -> 1
      h.b1 = s;
      h.b2 = 0;
      break;
    case 1:  // corners 1 -> 2
      h.b1 = 1 - s;
      h.b2 = 1 - h.b1;
      break;
    default:  // corners 2 -> 0
      h.b1 = 0;
      h.b2 = 1 - s;
      break;
  }
  SurfaceHit placed = *scene_.reattach(h);
  placed.t = 0;
  if (dot(placed.normal, facing) < 0) placed.normal = -placed.normal;
  return placed;
}

std::vector<std::uint32_t> Walker::holding(const SurfaceHit& hit) const {
  if (hit.triangle < 0 || static_cast<std::size_t>(hit.triangle) >= mesh_.triangle_count())
    return {};
  const auto own = static_cast<std::uint32_t>(hit.triangle);
  if (!triangle_usable(mesh_, own)) return {};
  const auto& t = mesh_.triangles[own];
  const std::array<double, 3> w{1 - hit.b1 - hit.b2, hit.b1, hit.b2};
  std::array<std::uint32_t, 3> support{};
  int n = 0;
  for (int c = 0; c < 3; ++c)
    if (w[c] > kOnEdge) support[n++] = t[c];
  std::vector<std::uint32_t> found{own};
  if (n == 3 || n == 0) return found;
  // Step across the edges that hold every supporting vertex: the one edge a point on an edge
  // lies on, or the edges around the vertex a point on a vertex is.
  for (std::size_t next = 0; next < found.size() && found.size() < kMaxFan; ++next) {
    const auto& tri = mesh_.triangles[found[next]];
    for (int e = 0; e < 3; ++e) {
      const std::uint32_t a = tri[e], b = tri[(e + 1) % 3];
      bool holds = true;
      for (int k = 0; k < n; ++k)
        holds = holds && (support[k] == a || support[k] == b);
      if (!holds) continue;
      const std::uint32_t across = adjacency_.neighbour(found[next], e);
      if (across != kNone && std::find(found.begin(), found.end(), across) == found.end())
        found.push_back(across);
    }
  }
  return found;
}

std::vector<SurfaceHit> Walker::walk(const SurfaceHit& from, const SurfaceHit& to,
                                     std::size_t max_triangles, const std::string& where) const {
  const std::vector<std::uint32_t> starts = holding(from);
  const std::vector<std::uint32_t> ends = holding(to);
  if (starts.empty() || ends.empty())
    throw PathError("a point " + where + " names no usable triangle of its mesh");
  const auto is_end = [&](std::uint32_t k) {
    return std::find(ends.begin(), ends.end(), k) != ends.end();
  };
  std::vector<SurfaceHit> out{from};
  for (std::uint32_t k : starts)
    if (is_end(k)) {  // one triangle holds both
      finish(out, k, to);
      return out;
    }

  // Every way out of the triangles holding `from` (a crossed edge into a triangle that does
  // not hold it) is a direction along the cut: usually two, one each way. Walk them all, each
  // step advancing the one walked least far, and keep the first to reach `to`: the short way
  // round, whatever the mesh's facets make the first step look like.
  std::vector<Way> ways;
  for (std::uint32_t k : starts) {
    const Sides s = sides(k);
    if (!s.straddles()) continue;
    for (int e = 0; e < 3; ++e) {
      if (!s.crossed(e)) continue;
      const std::uint32_t across = adjacency_.neighbour(k, e);
      if (across != kNone && std::find(starts.begin(), starts.end(), across) != starts.end())
        continue;
      Way w;
      w.current = k;
      w.exit = e;
      w.here = s;
      w.out.push_back(from);
      ways.push_back(std::move(w));
    }
  }
  if (ways.empty())
    throw PathError("the cut plane " + where + " does not cross the mesh at the first point");
  std::string failure;
  for (;;) {
    Way* next = nullptr;
    for (Way& w : ways)
      if (w.state != Way::failed && (!next || w.length < next->length)) next = &w;
    if (!next)
      throw PathError(failure.empty() ? "the path " + where + " lost the cut plane" : failure);
    if (next->state == Way::arrived) return std::move(next->out);
    step(*next, is_end, to, max_triangles, where);
    if (next->state == Way::failed && failure.empty()) failure = next->error;
  }
}

void Walker::step(Way& w, const std::function<bool(std::uint32_t)>& is_end, const SurfaceHit& to,
                  std::size_t max_triangles, const std::string& where) const {
  const auto fail = [&](std::string message) {
    w.state = Way::failed;
    w.error = std::move(message);
  };
  if (++w.steps > max_triangles)
    return fail("the path " + where + " does not reach its end within " +
                std::to_string(max_triangles) + " triangles");
  const SurfaceHit& previous = w.out.back();
  w.out.push_back(crossing(w.current, w.exit, w.here.parameter(w.exit), previous.normal));
  w.length += length(w.out.back().point - w.out[w.out.size() - 2].point);
  const std::uint32_t next = adjacency_.neighbour(w.current, w.exit);
  if (next == kNone)
    return fail("the path leaves the mesh " + where +
                ": a hole, the border of the mesh or an edge shared by more than two "
                "triangles lies between them");
  const int entry = adjacency_.neighbour_edge(w.current, w.exit);
  w.current = next;
  if (is_end(w.current)) {
    const std::size_t before = w.out.size();
    finish(w.out, w.current, to);
    for (std::size_t k = before; k < w.out.size(); ++k)
      w.length += length(w.out[k].point - w.out[k - 1].point);
    w.state = Way::arrived;
    return;
  }
  w.here = sides(w.current);
  w.exit = -1;
  for (int e = 0; e < 3; ++e)
    if (e != entry && w.here.crossed(e)) w.exit = e;
  if (w.exit < 0)  // cannot happen: the entry edge is crossed, so another one is
    fail("the path " + where + " lost the cut plane");
}

void Walker::finish(std::vector<SurfaceHit>& out, std::uint32_t last, const SurfaceHit& to) const {
  if (last != static_cast<std::uint32_t>(to.triangle)) {
    // `to` lies on an edge or vertex of `last`: the same point bound to `last` first.
    const auto& own = mesh_.triangles[static_cast<std::size_t>(to.triangle)];
    const auto& t = mesh_.triangles[last];
    const std::array<double, 3> w{1 - to.b1 - to.b2, to.b1, to.b2};
    std::array<double, 3> in_last{0, 0, 0};
    for (int c = 0; c < 3; ++c)
      if (w[c] > kOnEdge)
        for (int d = 0; d < 3; ++d)
          if (t[d] == own[c]) in_last[d] = w[c];
    const double sum = in_last[0] + in_last[1] + in_last[2];
    // The edge of `last` holding the point (a vertex: the edge starting there).
    int e = 0;
    for (int c = 0; c < 3; ++c)
      if (in_last[(c + 2) % 3] == 0) e = c;
    const double s = in_last[(e + 1) % 3] / sum;
    out.push_back(crossing(last, e, s, out.back().normal));
  }
  out.push_back(to);
}

std::vector<SurfaceHit> walk(const Scene& scene, const SurfaceHit& from, const SurfaceHit& to,
                             const Vec3d& cut_point, const Vec3d& cut_normal,
                             std::size_t max_triangles, const std::string& where) {
  if (!on_mesh(scene, from) || !on_mesh(scene, to))
    throw PathError("a path can only be walked on a mesh: a point " + where +
                    " lies on a plane or on no surface");
  if (from.surface != to.surface)
    throw PathError("the points " + where + " lie on different meshes");
  if (from.triangle == to.triangle) return {from, to};
  const double n = length(cut_normal);
  if (!(n > 0) || !std::isfinite(n) || !is_finite(cut_point))
    throw PathError("no cut plane " + where);
  return Walker(scene, from.surface, cut_point, cut_normal).walk(from, to, max_triangles, where);
}

/// The plane through a, b and the eye (or along the view direction of a parallel camera); the
/// plane through both holding their mean normal when that is degenerate.
std::optional<Vec3d> cut_normal(const SurfaceHit& a, const SurfaceHit& b, const Camera* camera) {
  const Vec3d ab = b.point - a.point;
  if (camera) {
    Vec3d n, p, q;
    if (camera->parallel_projection) {
      p = ab;
      q = camera->frame().w;
    } else {
      p = a.point - camera->position;
      q = b.point - camera->position;
    }
    n = cross(p, q);
    if (length(n) > 1e-12 * length(p) * length(q)) return n;
  }
  const Vec3d m = a.normal + b.normal;
  const Vec3d n = cross(ab, m);
  if (length(n) > 1e-12 * length(ab) * length(m)) return n;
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

std::vector<SurfaceHit> walk_between(const Scene& scene, const SurfaceHit& from,
                                     const SurfaceHit& to, const Vec3d& cut_point,
                                     const Vec3d& cut_normal, std::size_t max_triangles) {
  return walk(scene, from, to, cut_point, cut_normal, max_triangles, "between the two points");
}

SurfacePath trace_piece(const Scene& scene, const ProjectedStroke& projection,
                        const StrokePiece& piece, const Camera& camera) {
  SurfacePath path;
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
    const std::optional<Vec3d> n = cut_normal(a, hit, &camera);
    if (!n) throw PathError("no cut plane " + where);
    std::vector<SurfaceHit> steps = walk(scene, a, hit, a.point, *n, 100000, where);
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
    const std::optional<Vec3d> n = cut_normal(last, first, nullptr);
    if (!n) throw PathError("no cut plane " + where);
    std::vector<SurfaceHit> steps = walk(scene, last, first, last.point, *n, 100000, where);
    path.points.insert(path.points.end(), steps.begin() + 1, steps.end() - 1);
  }
  path.closed = true;
}

}  // namespace sketch
