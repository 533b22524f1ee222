// SPDX-License-Identifier: GPL-3.0-or-later
#include "comparison.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <optional>
#include <vector>

#include "sketch/geometry/triangle.h"

namespace sketch::validation {
namespace {

using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

constexpr std::size_t kMaxReproducers = 5;

void note(std::vector<std::string>& out, const std::string& what, const Ray& ray) {
  if (out.size() < kMaxReproducers) out.push_back(what + ": " + rays::hex(ray));
}

double rel_diff(double a, double b) {
  return std::abs(a - b) / std::max(std::abs(b), 1e-30);
}

/// A distance that bounds where the ray can meet the mesh (bounding sphere: centre, radius),
/// for rounding_delta when no hit tells.
double far_distance(const Vec3d& center, double radius, const Ray& ray) {
  return length(Vec3d(ray.origin) - center) + radius;
}

Vec3d vertex(const TriangleMesh& mesh, std::uint32_t k, int i) {
  return Vec3d(mesh.positions[mesh.triangles[k][i]]);
}

/// |cos| of the angle between the ray and triangle k's normal.
double incidence(const TriangleMesh& mesh, std::uint32_t k, const Ray& ray) {
  const Vec3d a = vertex(mesh, k, 0);
  const Vec3d n = cross(vertex(mesh, k, 1) - a, vertex(mesh, k, 2) - a);
  const Vec3d d(ray.direction);
  return std::abs(dot(n, d)) / (length(n) * length(d));
}

double longest_edge(const TriangleMesh& mesh, std::uint32_t k) {
  const Vec3d a = vertex(mesh, k, 0), b = vertex(mesh, k, 1), c = vertex(mesh, k, 2);
  return std::max({length(b - a), length(c - b), length(a - c)});
}

/// Distance from sketch's hit, taken on its triangle at its barycentrics, to the ray.
double hit_to_ray(const TriangleMesh& mesh, const MeshHit& h, const Ray& ray) {
  const double b1 = h.b1, b2 = h.b2;
  const Vec3d p = vertex(mesh, h.triangle, 0) * (1 - b1 - b2) + vertex(mesh, h.triangle, 1) * b1 +
                  vertex(mesh, h.triangle, 2) * b2;
  const Vec3d o(ray.origin), d(ray.direction);
  const double s = std::max(0.0, dot(p - o, d) / dot(d, d));
  return length(p - (o + d * s));
}

/// The nearest exact contacts are a T-junction: none strictly inside a triangle, and no vertex
/// shared by all of them.
bool is_tjunction(const TriangleMesh& mesh, const std::vector<ExactReference::Touch>& touches) {
  if (touches.empty()) return false;
  const double t0 = touches.front().t;
  std::vector<const ExactReference::Touch*> first;
  for (const auto& t : touches)
    if (t.t <= t0 + 1e-6 * std::abs(t0)) first.push_back(&t);
  for (const auto* t : first)
    if (t->interior) return false;
  for (std::uint32_t v : mesh.triangles[first.front()->triangle]) {
    bool shared = true;
    for (const auto* t : first) {
      const auto& tri = mesh.triangles[t->triangle];
      shared = shared && (tri[0] == v || tri[1] == v || tri[2] == v);
    }
    if (shared) return false;
  }
  return true;
}

}  // namespace

double shallow_factor(double cos) {
  return std::max(1.0, kShallowCos / std::max(cos, 1e-12));
}

Figures& Figures::operator+=(const Figures& o) {
  rays += o.rays;
  exact_through += o.exact_through;
  sketch_hits += o.sketch_hits;
  exact_hits += o.exact_hits;
  false_misses += o.false_misses;
  false_hits += o.false_hits;
  grazing += o.grazing;
  tjunction += o.tjunction;
  wrong_triangle += o.wrong_triangle;
  nearer_missed += o.nearer_missed;
  nearer_grazing += o.nearer_grazing;
  ties += o.ties;
  t_errors += o.t_errors;
  cgal_wrong += o.cgal_wrong;
  crossing += o.crossing;
  crossing_disagreements += o.crossing_disagreements;
  max_rel_dt = std::max(max_rel_dt, o.max_rel_dt);
  max_rel_dt_all = std::max(max_rel_dt_all, o.max_rel_dt_all);
  sketch_ms += o.sketch_ms;
  cgal_ms += o.cgal_ms;
  for (const auto& r : o.reproducers)
    if (reproducers.size() < kMaxReproducers) reproducers.push_back(r);
  return *this;
}

std::vector<bool> crossing_at_target(const TriangleMesh& mesh, const RaySet& set) {
  std::vector<bool> out(set.rays.size(), false);
  const auto& p = mesh.positions;
  if (set.kind == RayKind::edge) {
    for (std::size_t i = 0; i < set.rays.size(); ++i) {
      if (set.edge_uses[i] != 2) continue;
      const auto [ea, eb] = set.edge_vertices[i];
      const auto third = [&](std::uint32_t k) {
        for (std::uint32_t v : mesh.triangles[k])
          if (v != ea && v != eb) return p[v];
        return p[mesh.triangles[k][0]];
      };
      const auto [t0, t1] = set.neighbours[i];
      out[i] = ExactReference::opposite_sides(set.rays[i], p[ea], p[eb], third(t0), third(t1));
    }
  } else if (set.kind == RayKind::vertex) {
    std::vector<std::vector<std::uint32_t>> around(p.size());
    std::vector<bool> aimed(p.size(), false);
    for (std::uint32_t v : set.target_vertex)
      aimed[v] = true;
    for (std::uint32_t k = 0; k < mesh.triangle_count(); ++k)
      if (triangle_usable(mesh, k))
        for (std::uint32_t v : mesh.triangles[k])
          if (aimed[v]) around[v].push_back(k);
    // Closed umbrellas: each other vertex of the triangles around v is in exactly two of them.
    std::vector<bool> closed(p.size(), false);
    for (std::uint32_t v = 0; v < p.size(); ++v) {
      if (!aimed[v] || around[v].size() < 3) continue;
      std::vector<std::uint32_t> others;
      for (std::uint32_t k : around[v])
        for (std::uint32_t w : mesh.triangles[k])
          if (w != v) others.push_back(w);
      std::sort(others.begin(), others.end());
      bool ok = true;
      for (std::size_t j = 0; j < others.size() && ok; j += 2)
        ok = j + 1 < others.size() && others[j] == others[j + 1] &&
             (j + 2 >= others.size() || others[j + 2] != others[j]);
      closed[v] = ok;
    }
    for (std::size_t i = 0; i < set.rays.size(); ++i) {
      const std::uint32_t v = set.target_vertex[i];
      if (!closed[v]) continue;
      int side = 0;
      bool same = true;
      for (std::uint32_t k : around[v]) {
        const auto& t = mesh.triangles[k];
        const int o = ExactReference::orientation(set.rays[i].origin, p[t[0]], p[t[1]], p[t[2]]);
        if (o == 0 || (side != 0 && o != side)) {
          same = false;
          break;
        }
        side = o;
      }
      out[i] = same;
    }
  }
  return out;
}

Figures compare(const std::string& mesh_name, const std::string& builder, const MeshBvh& bvh,
                const ExactReference& ref, const RaySet& set) {
  return compare(
      mesh_name, builder, bvh.mesh(), [&bvh](const Ray& r) { return bvh.closest_hit(r); }, ref,
      set);
}

Figures compare(const std::string& mesh_name, const std::string& engine, const TriangleMesh& mesh,
                const ClosestHit& closest_hit, const ExactReference& ref, const RaySet& set) {
  Figures f;
  f.mesh = mesh_name;
  f.builder = engine;
  f.kind = set.kind;
  f.rays = set.rays.size();
  f.exact_through = set.exact_through;
  const BBox bounds = mesh.bounds();
  const Vec3d center = (Vec3d(bounds.lower) + Vec3d(bounds.upper)) * 0.5;
  const double radius = 0.5 * length(Vec3d(bounds.upper) - Vec3d(bounds.lower));

  std::vector<std::optional<MeshHit>> ours(set.rays.size());
  auto start = Clock::now();
  for (std::size_t i = 0; i < set.rays.size(); ++i)
    ours[i] = closest_hit(set.rays[i]);
  f.sketch_ms = ms_since(start);

  std::vector<std::optional<ReferenceHit>> theirs(set.rays.size());
  start = Clock::now();
  for (std::size_t i = 0; i < set.rays.size(); ++i)
    theirs[i] = ref.first_intersection(set.rays[i]);
  f.cgal_ms = ms_since(start);

  const std::vector<bool> crossing = crossing_at_target(mesh, set);
  for (std::size_t i = 0; i < set.rays.size(); ++i) {
    const Ray& ray = set.rays[i];
    const auto& s = ours[i];
    const auto& c = theirs[i];
    const std::size_t disagreements_before = f.disagreements();
    const double dlen = length(Vec3d(ray.direction));
    const double distance =
        s ? double(s->t) * dlen : (c ? c->t * dlen : far_distance(center, radius, ray));
    const double delta = rounding_delta(distance);

    // Is sketch's hit where the ray is? And what is the exact answer?
    bool exact;
    bool sketch_near_ray = false;
    if (s) {
      ++f.sketch_hits;
      // Float barycentrics place the point to within a few ulps of the distance plus the
      // triangle's size, divided by the cosine of the incidence when the ray is shallow.
      sketch_near_ray = hit_to_ray(mesh, *s, ray) <=
                        rounding_delta((distance + longest_edge(mesh, s->triangle)) *
                                       shallow_factor(incidence(mesh, s->triangle, ray)));
      if (!sketch_near_ray) {
        ++f.wrong_triangle;
        note(f.reproducers, f.mesh + " wrong triangle " + std::to_string(s->triangle), ray);
      }
      exact = ref.hits_triangle(ray, s->triangle) || ref.hits_any(ray);
    } else {
      exact = ref.hits_any(ray);
    }
    if (exact) ++f.exact_hits;
    if (c.has_value() != exact) ++f.cgal_wrong;

    if (s && !exact) {
      if (sketch_near_ray) {
        ++f.grazing;
      } else {
        ++f.false_hits;
        note(f.reproducers, f.mesh + " false hit", ray);
      }
    } else if (!s && exact) {
      if (ref.hits_any_robustness(ray, delta) == Robustness::grazing) {
        ++f.grazing;
      } else if (is_tjunction(mesh, ref.touches(ray))) {
        ++f.tjunction;
        note(f.reproducers, f.mesh + " miss at a t-junction (allowed)", ray);
      } else {
        ++f.false_misses;
        note(f.reproducers, f.mesh + " false miss", ray);
      }
    }

    if (crossing[i]) {
      ++f.crossing;
      if (f.disagreements() != disagreements_before) ++f.crossing_disagreements;
    }

    if (s && c) {
      const double rel = rel_diff(double(s->t), c->t);
      const double cos_s = incidence(mesh, s->triangle, ray);
      const double scale_s = std::max(c->t * dlen, longest_edge(mesh, s->triangle));
      const double err = std::abs(double(s->t) - c->t) * dlen;
      if (s->triangle == c->triangle) {
        f.max_rel_dt_all = std::max(f.max_rel_dt_all, rel);
        if (cos_s >= kShallowCos && c->t * dlen >= longest_edge(mesh, s->triangle))
          f.max_rel_dt = std::max(f.max_rel_dt, rel);
        if (err > kTTolerance * scale_s * shallow_factor(cos_s)) {
          ++f.t_errors;
          note(f.reproducers, f.mesh + " t differs by " + std::to_string(rel), ray);
        }
      } else if (err <= kTTolerance * std::max(scale_s, longest_edge(mesh, c->triangle)) *
                            shallow_factor(std::min(cos_s, incidence(mesh, c->triangle, ray)))) {
        ++f.ties;
      } else if (c->t < double(s->t)) {
        // CGAL found a nearer hit: is there, robustly, a surface in front of sketch's hit?
        if (!ref.hits_triangle(ray, c->triangle)) {
          ++f.cgal_wrong;
        } else if (ref.hits_before_robustly(ray, 0.5 * (c->t + double(s->t)), delta)) {
          ++f.nearer_missed;
          note(f.reproducers,
               f.mesh + " nearer hit missed on triangle " + std::to_string(c->triangle), ray);
        } else {
          ++f.nearer_grazing;
        }
      } else if (ref.hits_triangle(ray, s->triangle)) {
        ++f.cgal_wrong;  // sketch's hit is nearer and exactly on its triangle
      } else {
        ++f.nearer_grazing;  // sketch's nearer hit is on its triangle only within rounding
      }
    }
  }
  return f;
}

void print_figures_header() {
  std::printf(
      "Columns: hits = sketch hits; agree%% = hit/miss agreement with exact predicates; fmiss, "
      "fhit "
      "= robust false misses/hits; graze = disagreements within rounding; tjunc = misses at "
      "t-junctions; wrtri = hit point off the ray; nearr = nearer robust hit missed; ngraz = depth "
      "disagreement within rounding; terr = t errors; ties = other triangle, same point; cgalx = "
      "CGAL first_intersection contradicted; dt/t = max relative t difference with CGAL, same "
      "triangle, well-conditioned (all: every hit); thru = aimed rays meeting their target "
      "exactly; xing = aimed rays crossing the surface at their target (the others only touch "
      "it); xdis = disagreements among those. Rules: tests/validation/comparison.h\n");
  std::printf(
      "%-20s %-6s %-6s %7s %7s %9s %5s %5s %5s %5s %5s %5s %5s %5s %5s %5s %8s %8s %6s "
      "%7s %7s %6s %5s\n",
      "mesh", "bvh", "kind", "rays", "hits", "agree%", "fmiss", "fhit", "graze", "tjunc", "wrtri",
      "nearr", "ngraz", "terr", "ties", "cgalx", "dt/t", "dt/t all", "thru", "sk_ms", "cgal_ms",
      "xing", "xdis");
}

void print_figures(const Figures& f) {
  std::printf(
      "%-20s %-6s %-6s %7zu %7zu %9.5f %5zu %5zu %5zu %5zu %5zu %5zu %5zu %5zu %5zu "
      "%5zu %8.1e %8.1e %6zu %7.1f %7.1f %6zu %5zu\n",
      f.mesh.c_str(), f.builder.c_str(), rays::ray_kind_name(f.kind), f.rays, f.sketch_hits,
      f.agreement_percent(), f.false_misses, f.false_hits, f.grazing, f.tjunction, f.wrong_triangle,
      f.nearer_missed, f.nearer_grazing, f.t_errors, f.ties, f.cgal_wrong, f.max_rel_dt,
      f.max_rel_dt_all, f.exact_through, f.sketch_ms, f.cgal_ms, f.crossing,
      f.crossing_disagreements);
  for (const auto& r : f.reproducers)
    std::printf("    reproducer: %s\n", r.c_str());
  std::fflush(stdout);
}

namespace {

bool same_hit(const std::optional<MeshHit>& a, const std::optional<MeshHit>& b) {
  if (a.has_value() != b.has_value()) return false;
  return !a || (a->t == b->t && a->triangle == b->triangle && a->b1 == b->b1 && a->b2 == b->b2);
}

std::string describe(const char* what, const std::optional<MeshHit>& a,
                     const std::optional<MeshHit>& b) {
  char buf[200];
  if (a && b)
    std::snprintf(buf, sizeof buf, "%s: BVH t %a on %u, other t %a on %u", what, a->t, a->triangle,
                  b->t, b->triangle);
  else
    std::snprintf(buf, sizeof buf, "%s: BVH %s, other %s", what, a ? "hits" : "misses",
                  b ? "hits" : "misses");
  return buf;
}

}  // namespace

BruteForceFigures compare_brute_force(const MeshBvh& bvh, const RaySet& set, std::size_t count) {
  BruteForceFigures f;
  count = std::min(count, set.rays.size());
  auto start = Clock::now();
  for (std::size_t i = 0; i < count; ++i) {
    const Ray& ray = set.rays[i];
    const auto a = bvh.closest_hit(ray);
    const auto b = closest_hit_brute_force(bvh.mesh(), ray);
    ++f.rays;
    if (a) ++f.hits;
    if (!same_hit(a, b)) {
      ++f.mismatches;
      note(f.reproducers, describe("brute force", a, b), ray);
    }
  }
  f.ms = ms_since(start);
  // The hinted query, as StrokeCaster chains it along a stroke, and the packets, as it casts a
  // whole stroke, must give the same answers.
  std::vector<std::optional<MeshHit>> packets(set.rays.size());
  bvh.closest_hits_coherent(set.rays, packets);
  std::uint32_t hint = 0;
  for (std::size_t i = 0; i < set.rays.size(); ++i) {
    const Ray& ray = set.rays[i];
    const auto a = bvh.closest_hit(ray);
    const auto b = bvh.closest_hit(ray, hint);
    ++f.hinted_rays;
    if (!same_hit(a, b)) {
      ++f.hinted_mismatches;
      note(f.reproducers, describe("hinted", a, b), ray);
    }
    if (!same_hit(a, packets[i])) {
      ++f.hinted_mismatches;
      note(f.reproducers, describe("packets", a, packets[i]), ray);
    }
  }
  return f;
}

LeakFigures count_leaks(const TriangleMesh& mesh, const ExactReference& ref, const RaySet& edges) {
  LeakFigures f;
  const auto& p = mesh.positions;
  for (std::size_t i = 0; i < edges.rays.size(); ++i) {
    const Ray& ray = edges.rays[i];
    const auto [t0, t1] = edges.neighbours[i];
    const auto [ea, eb] = edges.edge_vertices[i];
    const auto third = [&](std::uint32_t k) {
      for (std::uint32_t v : mesh.triangles[k])
        if (v != ea && v != eb) return p[v];
      return p[mesh.triangles[k][0]];
    };
    if (!ExactReference::opposite_sides(ray, p[ea], p[eb], third(t0), third(t1))) continue;
    if (!ref.hits_triangle(ray, t0) && !ref.hits_triangle(ray, t1)) continue;
    ++f.crossing_rays;

    const RayD rd{Vec3d(ray.origin), Vec3d(ray.direction)};
    const WatertightRay wr(ray);
    bool cramer = false, watertight = false;
    for (std::uint32_t k : {t0, t1}) {
      const auto& t = mesh.triangles[k];
      cramer = cramer || intersect_cramer(rd, Vec3d(p[t[0]]), Vec3d(p[t[1]]), Vec3d(p[t[2]]));
      TriangleHit h;
      watertight = watertight ||
                   intersect_watertight(wr, p[t[0]], p[t[1]], p[t[2]], ray.t_min, ray.t_max, h);
    }
    if (!cramer) ++f.cramer_leaks;
    if (!watertight) {
      ++f.watertight_leaks;
      note(f.reproducers,
           "watertight leak between triangles " + std::to_string(t0) + " and " + std::to_string(t1),
           ray);
    }
  }
  return f;
}

}  // namespace sketch::validation
