// SPDX-License-Identifier: GPL-3.0-or-later
// Rays aimed at shared edges: the benchmark's (from the front, they all hit) and the
// validation's (from either side, exactly through a float point of the edge).
#include <algorithm>
#include <unordered_map>

#include "aiming.h"
#include "ray_sets/ray_set.h"
#include "sampling.h"

namespace sketch::rays {
namespace {

/// Does the line o + t d (t > 0) meet triangle abc, edges included? In double, where the
/// float inputs are exact and the products nearly so: far finer than float rounding.
bool hits_exactly(const Vec3d& o, const Vec3d& d, const Vec3d& a, const Vec3d& b, const Vec3d& c) {
  const double u = dot(d, cross(b - o, c - o));
  const double v = dot(d, cross(c - o, a - o));
  const double w = dot(d, cross(a - o, b - o));
  const bool inside = (u >= 0 && v >= 0 && w >= 0) || (u <= 0 && v <= 0 && w <= 0);
  if (!inside || (u == 0 && v == 0 && w == 0)) return false;
  const Vec3d n = cross(b - a, c - a);
  return dot(n, a - o) / dot(n, d) > 0;
}

/// An edge of a random triangle, and the triangles that contain it.
struct CandidateEdge {
  std::uint32_t a, b, first, second = ~0u;
  int uses = 0;
};

/// Edges of up to 2 count random usable triangles (keyed by their sorted vertex ids), with the
/// first two triangles of the whole mesh that contain each.
std::unordered_map<std::uint64_t, CandidateEdge> candidate_edges(const TriangleMesh& mesh,
                                                                 std::size_t count,
                                                                 detail::Sampler& s) {
  const std::size_t n = mesh.triangle_count();
  auto key = [](std::uint32_t a, std::uint32_t b) {
    return (std::uint64_t(std::min(a, b)) << 32) | std::max(a, b);
  };
  std::unordered_map<std::uint64_t, CandidateEdge> edges;
  for (std::size_t i = 0; i < 2 * count; ++i) {
    const auto k = static_cast<std::uint32_t>(s.index(n));
    if (!triangle_usable(mesh, k)) continue;
    const int j = static_cast<int>(s.index(3));
    const auto& t = mesh.triangles[k];
    edges.emplace(key(t[j], t[(j + 1) % 3]), CandidateEdge{t[j], t[(j + 1) % 3], ~0u});
  }
  for (std::uint32_t k = 0; k < n; ++k) {
    const auto& t = mesh.triangles[k];
    for (int j = 0; j < 3; ++j) {
      auto it = edges.find(key(t[j], t[(j + 1) % 3]));
      if (it == edges.end()) continue;
      CandidateEdge& e = it->second;
      if (e.uses == 0) e.first = k;
      if (e.uses == 1) e.second = k;
      ++e.uses;
    }
  }
  return edges;
}

}  // namespace

RaySet facing_edge_rays(const TriangleMesh& mesh, std::size_t count, std::uint64_t seed) {
  RaySet set;
  set.kind = RayKind::edge;
  if (mesh.triangle_count() == 0) return set;
  detail::Sampler s(seed);
  const auto edges = candidate_edges(mesh, count, s);
  const detail::Sphere sphere = detail::bounding_sphere(mesh);
  auto p = [&](std::uint32_t i) { return Vec3d(mesh.positions[i]); };
  for (const auto& [unused, e] : edges) {
    if (set.rays.size() >= count) break;
    if (e.uses != 2 || !triangle_usable(mesh, e.first) || !triangle_usable(mesh, e.second))
      continue;
    const Vec3d n1 = detail::triangle_normal(mesh, e.first);
    const Vec3d n2 = detail::triangle_normal(mesh, e.second);
    Vec3d d = n1 + n2;
    if (length(d) < 1e-3) continue;
    d = -normalize(normalize(d) + s.unit_vector() * 0.3);
    // Both triangles face the ray the same way: no fold, so the edge's interior is covered.
    if (dot(d, n1) > -0.2 || dot(d, n2) > -0.2) continue;
    const Vec3d target = p(e.a) + (p(e.b) - p(e.a)) * s.uniform(0.1, 0.9);
    const Ray ray = RayD{target - d * (1.5 * sphere.radius), d}.to_float();
    const Vec3d o(ray.origin), dir(ray.direction);
    const auto& t1 = mesh.triangles[e.first];
    const auto& t2 = mesh.triangles[e.second];
    if (!hits_exactly(o, dir, p(t1[0]), p(t1[1]), p(t1[2])) &&
        !hits_exactly(o, dir, p(t2[0]), p(t2[1]), p(t2[2])))
      continue;
    set.rays.push_back(ray);
    set.targets.push_back(target);
    set.neighbours.push_back({e.first, e.second});
    set.edge_vertices.push_back({e.a, e.b});
    set.edge_uses.push_back(2);
  }
  return set;
}

RaySet edge_rays(const TriangleMesh& mesh, const std::vector<SharedEdge>& edges, std::size_t count,
                 std::uint64_t seed) {
  RaySet set;
  set.kind = RayKind::edge;
  if (edges.empty()) return set;
  detail::Sampler s(seed);
  const detail::Sphere sphere = detail::bounding_sphere(mesh);
  set.rays.reserve(count);
  while (set.rays.size() < count) {
    const SharedEdge& e = edges[s.index(edges.size())];
    const Vec3f a = mesh.positions[e.a], b = mesh.positions[e.b];
    const float t = s.coin() ? 0.5f : static_cast<float>(s.uniform(0.05, 0.95));
    const Vec3d n = normalize(detail::triangle_normal(mesh, e.t[0]) +
                              detail::triangle_normal(mesh, e.t[1]) + Vec3d{1e-9, 2e-9, 3e-9});
    if (!detail::append_aimed_ray(s, sphere, a + (b - a) * t, n, set)) continue;
    set.neighbours.push_back(e.t);
    set.edge_vertices.push_back({e.a, e.b});
    set.edge_uses.push_back(e.uses);
  }
  return set;
}

}  // namespace sketch::rays
