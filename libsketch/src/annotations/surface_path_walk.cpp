// SPDX-License-Identifier: BSD-3-Clause
// Walking a cut plane across a mesh. Each vertex is on the plane's positive side when its
// signed distance is >= 0, negative otherwise: a vertex exactly on the plane is taken as just
// off it (on the positive side). Every vertex gets the same side in every triangle (the same
// arithmetic on the same position), so the walk enters a triangle through an edge with ends on
// opposite sides and always finds exactly one other such edge to leave through: it never has
// to decide which way to go at a vertex. Where the plane passes exactly through a vertex, the
// crossings there land on the vertex itself (the edge parameter is 0 or 1), once for each
// triangle of its fan the walk steps through.
//
// The walk is a search along the cut: every way out of `from` is followed, the one walked
// least far first, and the first to reach `to` wins. A plane meets a triangle in one segment,
// so no triangle is worth entering twice: a way that comes to a triangle another way has been
// through stops there. At an edge shared by three or more triangles (which the adjacency leaves
// without a neighbour) the way branches into each other triangle on that edge. A way stops
// where it leaves the sweep, at a border or a hole, or after max_triangles steps.
#include "surface_path_walk.h"

#include <algorithm>
#include <cmath>
#include <unordered_set>

namespace sketch::path_walk {
namespace {

constexpr std::uint32_t kNone = MeshAdjacency::kNoTriangle;
/// A barycentric at most this small puts a point on its triangle's edge (or vertex): the
/// triangles across it hold the point too, and the walk may start or end in them.
constexpr double kOnEdge = 1e-9;
/// Most triangles searched around a vertex for where a walk starts or ends.
constexpr std::size_t kMaxFan = 256;
/// Most ways one walk follows at once (branches at non-manifold edges beyond it are dropped).
constexpr std::size_t kMaxWays = 64;

double magnitude(const Vec3d& p) {
  return std::max({std::abs(p.x), std::abs(p.y), std::abs(p.z)});
}

/// How far outside its sweep a crossing may be found by rounding alone: a little of the
/// segment's length, and of the size of the coordinates involved.
double rounding_slack(const Vec3d& a, const Vec3d& b, const Vec3d& c) {
  return 1e-9 * length(b - a) + 1e-13 * (magnitude(a) + magnitude(b) + magnitude(c));
}

double distance_to_segment(const Vec3d& p, const Vec3d& a, const Vec3d& b) {
  const Vec3d ab = b - a;
  const double ll = dot(ab, ab);
  const double t = ll > 0 ? std::clamp(dot(p - a, ab) / ll, 0.0, 1.0) : 0.0;
  return length(p - (a + ab * t));
}

/// Why a way stopped; the worst over all ways is what the error says.
enum class Failure { none, loop, steps, sweep, border };

class Walker {
 public:
  Walker(const Scene& scene, int surface, const Vec3d& cut_point, const Vec3d& cut_normal,
         const Sweep& sweep, OpenEdges& open_edges)
      : scene_(scene),
        surface_(surface),
        mesh_(scene.mesh(surface)),
        placement_(scene.placement(surface)),
        adjacency_(scene.adjacency(surface)),
        point_(cut_point),
        normal_(cut_normal / length(cut_normal)),
        sweep_(sweep),
        open_edges_(open_edges) {}

  /// The walk, or nullopt when no way gets through (failure() says why). Throws PathError
  /// when the points name no usable triangle or the plane does not cross the mesh at `from`.
  std::optional<std::vector<SurfaceHit>> walk(const SurfaceHit& from, const SurfaceHit& to,
                                              std::size_t max_triangles, const std::string& where);
  Failure failure() const { return failure_; }

 private:
  struct Sides {
    std::array<double, 3> d;  ///< signed distances of the corners to the plane
    std::array<bool, 3> positive;
    bool straddles() const { return positive[0] != positive[1] || positive[1] != positive[2]; }
    bool crossed(int e) const { return positive[e] != positive[(e + 1) % 3]; }
    /// Where the plane crosses edge e (a crossed edge), from corner e (0) to corner e+1 (1).
    double parameter(int e) const { return d[e] / (d[e] - d[(e + 1) % 3]); }
  };
  /// One way along the cut from `from`: where it is, and what it has walked.
  struct Way {
    enum State { walking, arrived, failed } state = walking;
    std::uint32_t current = 0;
    int exit = -1;
    Sides here{};  ///< of `current`
    std::vector<SurfaceHit> out;
    double length = 0;
    std::size_t steps = 0;
  };

  Sides sides(std::uint32_t triangle) const;
  /// The point at `s` along edge e of the triangle (one barycentric exactly 0), facing like
  /// `facing`.
  SurfaceHit crossing(std::uint32_t triangle, int e, double s, const Vec3d& facing) const;
  /// The triangles holding `hit`: its own, those across the edge or around the vertex it lies
  /// on (across non-manifold edges too), and copies of its own (the same three vertices).
  /// Empty when the hit names no usable triangle of the mesh.
  std::vector<std::uint32_t> holding(const SurfaceHit& hit);
  /// Crosses `w.exit` into the next triangle (or triangles: branches go to `branches`).
  void step(Way& w, std::vector<Way>& branches);
  /// Enters `triangle` through its edge `entry`: arrives when it holds `to`.
  void enter(Way& w, std::uint32_t triangle, int entry);
  /// Appends `to`, reached in triangle `last` (preceded by itself bound to `last` when that is
  /// not its own triangle).
  void finish(std::vector<SurfaceHit>& out, std::uint32_t last, const SurfaceHit& to) const;
  void fail(Way& w, Failure why) {
    w.state = Way::failed;
    failure_ = std::max(failure_, why);
  }

  const Scene& scene_;
  int surface_;
  const TriangleMesh& mesh_;
  const AffineTransform& placement_;
  const MeshAdjacency& adjacency_;
  Vec3d point_, normal_;
  const Sweep& sweep_;
  OpenEdges& open_edges_;
  // Per walk:
  const SurfaceHit* to_ = nullptr;
  std::vector<std::uint32_t> ends_;
  std::unordered_set<std::uint32_t> visited_;
  std::size_t max_triangles_ = 0;
  Failure failure_ = Failure::none;
};

Walker::Sides Walker::sides(std::uint32_t triangle) const {
  Sides s;
  const auto& t = mesh_.triangles[triangle];
  for (int c = 0; c < 3; ++c) {
    s.d[c] = dot(placement_.apply_point(Vec3d(mesh_.positions[t[c]])) - point_, normal_);
    s.positive[c] = s.d[c] >= 0;
  }
  return s;
}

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

std::vector<std::uint32_t> Walker::holding(const SurfaceHit& hit) {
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
  if (n == 0) return found;
  // The triangles across edge e of `k`: its neighbour, or the others on a non-manifold edge.
  const auto across = [&](std::uint32_t k, int e) {
    const std::uint32_t next = adjacency_.neighbour(k, e);
    if (next != kNone) return std::vector<OpenEdges::Side>{{next, 0}};
    return open_edges_.others(mesh_, adjacency_, k, e);
  };
  const auto add = [&](std::uint32_t k) {
    if (std::find(found.begin(), found.end(), k) == found.end()) found.push_back(k);
  };
  if (n == 3) {
    // Inside: only a copy of the triangle (the same three vertices, a scan's doubled face)
    // holds it too. A copy shares every edge; one that is its neighbour across one of them is
    // found (one that is not, across edges of three or more triangles only, is not looked for).
    auto sorted = t;
    std::sort(sorted.begin(), sorted.end());
    for (int e = 0; e < 3; ++e) {
      const std::uint32_t next = adjacency_.neighbour(own, e);
      if (next == kNone) continue;
      auto u = mesh_.triangles[next];
      std::sort(u.begin(), u.end());
      if (u == sorted) add(next);
    }
    return found;
  }
  // Step across the edges that hold every supporting vertex: the one edge a point on an edge
  // lies on, or the edges around the vertex a point on a vertex is.
  for (std::size_t next = 0; next < found.size() && found.size() < kMaxFan; ++next) {
    const std::uint32_t k = found[next];
    const auto& tri = mesh_.triangles[k];
    for (int e = 0; e < 3; ++e) {
      const std::uint32_t a = tri[e], b = tri[(e + 1) % 3];
      bool holds = true;
      for (int c = 0; c < n; ++c)
        holds = holds && (support[c] == a || support[c] == b);
      if (holds)
        for (const OpenEdges::Side& side : across(k, e))
          add(side.triangle);
    }
  }
  return found;
}

std::optional<std::vector<SurfaceHit>> Walker::walk(const SurfaceHit& from, const SurfaceHit& to,
                                                    std::size_t max_triangles,
                                                    const std::string& where) {
  const std::vector<std::uint32_t> starts = holding(from);
  ends_ = holding(to);
  if (starts.empty() || ends_.empty())
    throw PathError("a point " + where + " names no usable triangle of its mesh");
  to_ = &to;
  max_triangles_ = max_triangles;
  std::vector<SurfaceHit> out{from};
  for (std::uint32_t k : starts)
    if (std::find(ends_.begin(), ends_.end(), k) != ends_.end()) {  // one triangle holds both
      finish(out, k, to);
      return out;
    }

  // Every way out of the triangles holding `from` (a crossed edge into a triangle that does
  // not hold it) is a direction along the cut: usually two, one each way (within a wedge, one
  // of them leaves it at once).
  visited_.insert(starts.begin(), starts.end());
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
  std::vector<Way> branches;
  for (;;) {
    std::erase_if(ways, [](const Way& w) { return w.state == Way::failed; });
    if (ways.empty()) return std::nullopt;
    const auto next = std::min_element(
        ways.begin(), ways.end(), [](const Way& a, const Way& b) { return a.length < b.length; });
    if (next->state == Way::arrived) return std::move(next->out);
    step(*next, branches);
    for (Way& b : branches)
      if (ways.size() < kMaxWays) ways.push_back(std::move(b));
    branches.clear();
  }
}

void Walker::step(Way& w, std::vector<Way>& branches) {
  if (++w.steps > max_triangles_) return fail(w, Failure::steps);
  const SurfaceHit& previous = w.out.back();
  w.out.push_back(crossing(w.current, w.exit, w.here.parameter(w.exit), previous.normal));
  w.length += length(w.out.back().point - w.out[w.out.size() - 2].point);
  if (!sweep_.contains(w.out.back().point)) return fail(w, Failure::sweep);
  const std::uint32_t next = adjacency_.neighbour(w.current, w.exit);
  if (next != kNone) return enter(w, next, adjacency_.neighbour_edge(w.current, w.exit));
  // No neighbour: a border, or an edge of three or more triangles, where the surface goes on
  // in each of the others.
  const std::vector<OpenEdges::Side> others =
      open_edges_.others(mesh_, adjacency_, w.current, w.exit);
  if (others.empty()) return fail(w, Failure::border);
  for (std::size_t k = 1; k < others.size(); ++k) {
    Way branch = w;
    enter(branch, others[k].triangle, others[k].edge);
    if (branch.state != Way::failed) branches.push_back(std::move(branch));
  }
  enter(w, others[0].triangle, others[0].edge);
}

void Walker::enter(Way& w, std::uint32_t triangle, int entry) {
  w.current = triangle;
  if (std::find(ends_.begin(), ends_.end(), triangle) != ends_.end()) {
    const std::size_t before = w.out.size();
    finish(w.out, triangle, *to_);
    for (std::size_t k = before; k < w.out.size(); ++k)
      w.length += length(w.out[k].point - w.out[k - 1].point);
    w.state = Way::arrived;
    return;
  }
  // Another way has been here (or this one comes back round to where it started).
  if (!visited_.insert(triangle).second) return fail(w, Failure::loop);
  w.here = sides(triangle);
  w.exit = -1;
  for (int e = 0; e < 3; ++e)
    if (e != entry && w.here.crossed(e)) w.exit = e;
  if (w.exit < 0) fail(w, Failure::loop);  // cannot happen: the entry edge is crossed
}

void Walker::finish(std::vector<SurfaceHit>& out, std::uint32_t last, const SurfaceHit& to) const {
  if (last != static_cast<std::uint32_t>(to.triangle)) {
    // `to` lies on an edge or vertex of `last`, or inside it when `last` is a copy of its
    // triangle: the same point bound to `last` first.
    const auto& own = mesh_.triangles[static_cast<std::size_t>(to.triangle)];
    const auto& t = mesh_.triangles[last];
    const std::array<double, 3> w{1 - to.b1 - to.b2, to.b1, to.b2};
    std::array<double, 3> in_last{0, 0, 0};
    int inside = 0;
    for (int c = 0; c < 3; ++c)
      if (w[c] > kOnEdge)
        for (int d = 0; d < 3; ++d)
          if (t[d] == own[c]) {
            in_last[d] = w[c];
            ++inside;
          }
    const double sum = in_last[0] + in_last[1] + in_last[2];
    if (inside == 3) {
      SurfaceHit copy = to;
      copy.triangle = last;
      copy.b1 = in_last[1] / sum;
      copy.b2 = in_last[2] / sum;
      SurfaceHit placed = *scene_.reattach(copy);
      placed.t = 0;
      if (dot(placed.normal, out.back().normal) < 0) placed.normal = -placed.normal;
      out.push_back(placed);
    } else {
      // The edge of `last` holding the point (a vertex: the edge starting there).
      int e = 0;
      for (int c = 0; c < 3; ++c)
        if (in_last[(c + 2) % 3] == 0) e = c;
      const double s = in_last[(e + 1) % 3] / sum;
      out.push_back(crossing(last, e, s, out.back().normal));
    }
  }
  out.push_back(to);
}

std::string describe(Failure failure, const std::string& where, const Sweep& sweep,
                     std::size_t max_triangles) {
  switch (failure) {
    case Failure::border:
      return "the path leaves the mesh " + where +
             ": a hole or the border of the mesh lies between them";
    case Failure::sweep:
      return "the path " + where + " " + sweep.leaving;
    case Failure::steps:
      return "the path " + where + " does not reach its end within " +
             std::to_string(max_triangles) + " triangles";
    default:
      return "the cut plane " + where +
             " goes round without reaching the second point: they are not on one piece of "
             "the section";
  }
}

}  // namespace

bool on_mesh(const Scene& scene, const SurfaceHit& hit) {
  return hit.surface >= 0 && hit.surface < scene.surface_count() &&
         scene.kind(hit.surface) == SurfaceKind::mesh && hit.triangle >= 0;
}

bool Sweep::contains(const Vec3d& p) const {
  bool inside = lines > 0;
  for (int k = 0; k < lines && inside; ++k)
    inside =
        dot(p - origin[static_cast<std::size_t>(k)], inward[static_cast<std::size_t>(k)]) >= -slack;
  return inside || distance_to_segment(p, a, b) <= reach + slack;
}

Sweep Sweep::widened(double wider) const {
  Sweep s = *this;
  s.reach = std::max(reach, wider);
  return s;
}

double triangle_size(const Scene& scene, const SurfaceHit& hit) {
  if (!on_mesh(scene, hit)) return 0;
  const TriangleMesh& mesh = scene.mesh(hit.surface);
  if (static_cast<std::size_t>(hit.triangle) >= mesh.triangle_count()) return 0;
  const auto& t = mesh.triangles[static_cast<std::size_t>(hit.triangle)];
  std::array<Vec3d, 3> p;
  for (int c = 0; c < 3; ++c)
    p[static_cast<std::size_t>(c)] =
        scene.placement(hit.surface)
            .apply_point(Vec3d(mesh.positions[t[static_cast<std::size_t>(c)]]));
  return std::max({length(p[1] - p[0]), length(p[2] - p[1]), length(p[0] - p[2])});
}

Sweep Sweep::between_rays(const Vec3d& a, const Vec3d& b, const Camera& camera) {
  Sweep s;
  s.a = a;
  s.b = b;
  s.leaving =
      "leaves the part of the surface the pen swept between them: the surface between the two "
      "sample rays is not connected there (a hole, a fold hidden behind the surface, or two "
      "layers of the mesh that cross without sharing an edge)";
  if (camera.parallel_projection) {
    const Vec3d w = camera.frame().w;
    const Vec3d ab = b - a;
    Vec3d g = ab - w * (dot(ab, w) / dot(w, w));
    const double n = length(g);
    if (n > 0 && std::isfinite(n)) {
      g = g / n;
      s.lines = 2;
      s.origin = {a, b};
      s.inward = {g, -g};
    }
    s.slack = rounding_slack(a, b, Vec3d{});
    return s;
  }
  const Vec3d e = camera.position, da = a - e, db = b - e;
  const Vec3d n = cross(da, db);
  const Vec3d ga = cross(n, da), gb = cross(db, n);  // towards b, towards a
  if (length(ga) > 0 && length(gb) > 0 && is_finite(ga) && is_finite(gb)) {
    s.lines = 2;
    s.origin = {e, e};
    s.inward = {ga / length(ga), gb / length(gb)};
  }
  s.slack = rounding_slack(a, b, e);
  return s;
}

Sweep Sweep::around_segment(const Vec3d& a, const Vec3d& b) {
  Sweep s;
  s.a = a;
  s.b = b;
  s.reach = length(b - a);
  s.slack = rounding_slack(a, b, Vec3d{});
  s.leaving =
      "strays farther from the straight line between them than they are apart (a hole or a "
      "deep fold lies in the way)";
  return s;
}

std::vector<OpenEdges::Side> OpenEdges::others(const TriangleMesh& mesh,
                                               const MeshAdjacency& adjacency,
                                               std::uint32_t triangle, int edge) {
  std::vector<std::uint32_t> found;
  adjacency.others_on_edge(mesh, triangle, edge, found);
  std::vector<Side> sides;
  sides.reserve(found.size());
  for (const std::uint32_t h : found)
    sides.push_back({h / 3, static_cast<int>(h % 3)});
  return sides;
}

std::vector<SurfaceHit> walk_cut(const Scene& scene, const SurfaceHit& from, const SurfaceHit& to,
                                 const Vec3d& cut_point, const Vec3d& cut_normal,
                                 std::span<const Sweep> sweeps, std::size_t max_triangles,
                                 const std::string& where, OpenEdges& open_edges) {
  if (!on_mesh(scene, from) || !on_mesh(scene, to))
    throw PathError("a path can only be walked on a mesh: a point " + where +
                    " lies on a plane or on no surface");
  if (from.surface != to.surface)
    throw PathError("the points " + where + " lie on different meshes");
  if (from.triangle == to.triangle) return {from, to};
  const double n = length(cut_normal);
  if (!(n > 0) || !std::isfinite(n) || !is_finite(cut_point) || sweeps.empty())
    throw PathError("no cut plane " + where);
  Failure worst = Failure::none;
  for (const Sweep& sweep : sweeps) {
    Walker walker(scene, from.surface, cut_point, cut_normal, sweep, open_edges);
    if (auto path = walker.walk(from, to, max_triangles, where)) return std::move(*path);
    worst = std::max(worst, walker.failure());
  }
  throw PathError(describe(worst, where, sweeps.front(), max_triangles));
}

}  // namespace sketch::path_walk
