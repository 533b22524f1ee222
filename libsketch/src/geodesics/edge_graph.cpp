// SPDX-License-Identifier: BSD-3-Clause
#include "sketch/geodesics/edge_graph.h"

#include <algorithm>
#include <cmath>
#include <queue>

namespace sketch {

EdgeGraph::EdgeGraph(const TriangleMesh& mesh, const CancelToken* cancel) : mesh_(&mesh) {
  const std::size_t n = mesh.positions.size();
  first_.assign(n + 1, 0);
  CancelPoll poll(cancel);
  const auto each_edge = [&](auto&& f) {
    for (std::size_t k = 0; k < mesh.triangles.size(); ++k) {
      poll.tick();
      if (!triangle_usable(mesh, k)) continue;
      const auto& t = mesh.triangles[k];
      for (int e = 0; e < 3; ++e)
        f(t[e], t[(e + 1) % 3], static_cast<std::uint32_t>(k));
    }
  };
  each_edge([&](std::uint32_t a, std::uint32_t b, std::uint32_t) {
    ++first_[a + 1];
    ++first_[b + 1];
  });
  for (std::size_t v = 0; v < n; ++v)
    first_[v + 1] += first_[v];
  edges_.resize(first_[n]);
  std::vector<std::uint32_t> next(first_.begin(), first_.end() - 1);
  each_edge([&](std::uint32_t a, std::uint32_t b, std::uint32_t k) {
    edges_[next[a]++] = {b, k};
    edges_[next[b]++] = {a, k};
  });
}

namespace {

constexpr std::uint32_t kNone = 0xffffffffu;

MeshPoint corner(std::uint32_t triangle, int j) {
  return {triangle, j == 1 ? 1.0 : 0.0, j == 2 ? 1.0 : 0.0};
}

int corner_index(const TriangleMesh& mesh, std::uint32_t triangle, std::uint32_t vertex) {
  const auto& t = mesh.triangles[triangle];
  return t[0] == vertex ? 0 : (t[1] == vertex ? 1 : 2);
}

}  // namespace

std::optional<MeshPath> edge_graph_path(const EdgeGraph& graph, const MeshPoint& from,
                                        const MeshPoint& to, double max_length) {
  const TriangleMesh& mesh = graph.mesh();
  const Vec3d p = local_position(mesh, from), q = local_position(mesh, to);
  const auto position = [&](std::uint32_t v) { return Vec3d(mesh.positions[v]); };
  const auto& start = mesh.triangles[static_cast<std::size_t>(from.triangle)];
  const auto& goal = mesh.triangles[static_cast<std::size_t>(to.triangle)];

  double best = std::numeric_limits<double>::infinity();
  std::uint32_t best_corner = kNone;  // kNone with a finite best: the straight segment
  if (from.triangle == to.triangle) best = length(q - p);
  if (best > max_length) best = std::numeric_limits<double>::infinity();

  // A* over the vertices; g is the length from `from`, through a corner of its triangle.
  std::vector<double> g(mesh.positions.size(), std::numeric_limits<double>::infinity());
  std::vector<std::uint32_t> parent(mesh.positions.size(), kNone);
  std::vector<std::uint32_t> via(mesh.positions.size(), kNone);  // the edge's triangle
  using Entry = std::pair<double, std::uint32_t>;                // (g + h, vertex)
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  const auto push = [&](std::uint32_t v, double length_so_far, std::uint32_t from_vertex,
                        std::uint32_t triangle) {
    if (!(length_so_far < g[v])) return;
    const double f = length_so_far + length(q - position(v));
    if (f > max_length || !(f < best)) return;
    g[v] = length_so_far;
    parent[v] = from_vertex;
    via[v] = triangle;
    open.push({f, v});
  };
  for (std::uint32_t c : start)
    push(c, length(position(c) - p), kNone, static_cast<std::uint32_t>(from.triangle));
  while (!open.empty()) {
    const auto [f, v] = open.top();
    open.pop();
    if (!(f < best)) break;
    if (f > g[v] + length(q - position(v))) continue;  // a stale entry
    if (std::find(goal.begin(), goal.end(), v) != goal.end() && f < best) {
      best = f;  // g + |v - q|: the straight leg to `to` inside its triangle
      best_corner = v;
    }
    for (const EdgeGraph::Edge& e : graph.edges_of(v))
      push(e.vertex, g[v] + length(position(e.vertex) - position(v)), v, e.triangle);
  }
  if (!std::isfinite(best) || !(best <= max_length)) return std::nullopt;  // none reached

  MeshPath out;
  out.length = best;
  out.points.push_back(from);
  if (best_corner != kNone) {
    std::vector<std::uint32_t> chain;
    for (std::uint32_t v = best_corner; v != kNone; v = parent[v])
      chain.push_back(v);
    std::reverse(chain.begin(), chain.end());
    for (std::uint32_t v : chain)
      out.points.push_back(corner(via[v], corner_index(mesh, via[v], v)));
  }
  out.points.push_back(to);
  return out;
}

}  // namespace sketch
