// SPDX-License-Identifier: BSD-3-Clause
// Nearest points: on one triangle, and over a MeshBvh's wide tree.
#include "sketch/bvh/closest_point.h"

#include <algorithm>
#include <array>
#include <optional>
#include <utility>
#include <vector>

#include "leaf_intersect.h"
#include "sketch/bvh/mesh_bvh.h"

namespace sketch {

ClosestPoint closest_on_triangle(const Vec3d& p, const Vec3d& a, const Vec3d& b, const Vec3d& c) {
  const Vec3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = dot(ab, ap), d2 = dot(ac, ap);
  const Vec3d bp = p - b;
  const double d3 = dot(ab, bp), d4 = dot(ac, bp);
  const Vec3d cp = p - c;
  const double d5 = dot(ab, cp), d6 = dot(ac, cp);
  // Twice the signed areas of the sub-triangles opposite each vertex, in the plane's terms.
  const double vc = d1 * d4 - d3 * d2;
  const double vb = d5 * d2 - d1 * d6;
  const double va = d3 * d6 - d5 * d4;
  double b1 = 0, b2 = 0;
  if (d1 <= 0 && d2 <= 0) {
    // vertex a
  } else if (d3 >= 0 && d4 <= d3) {
    b1 = 1;  // vertex b
  } else if (vc <= 0 && d1 >= 0 && d3 <= 0) {
    b1 = d1 / (d1 - d3);  // edge ab
  } else if (d6 >= 0 && d5 <= d6) {
    b2 = 1;  // vertex c
  } else if (vb <= 0 && d2 >= 0 && d6 <= 0) {
    b2 = d2 / (d2 - d6);  // edge ac
  } else if (va <= 0 && d4 - d3 >= 0 && d5 - d6 >= 0) {
    b2 = (d4 - d3) / ((d4 - d3) + (d5 - d6));  // edge bc
    b1 = 1 - b2;
  } else {
    const double inv = 1 / (va + vb + vc);  // inside the face
    b1 = vb * inv;
    b2 = vc * inv;
  }
  ClosestPoint r;
  r.b1 = b1;
  r.b2 = b2;
  r.point = a + ab * b1 + ac * b2;
  const Vec3d d = r.point - p;
  r.distance2 = dot(d, d);
  return r;
}

namespace {

ClosestPoint on_triangle(const TriangleMesh& mesh, std::uint32_t k, const Vec3d& p) {
  const auto& t = mesh.triangles[k];
  ClosestPoint r = closest_on_triangle(p, Vec3d(mesh.positions[t[0]]), Vec3d(mesh.positions[t[1]]),
                                       Vec3d(mesh.positions[t[2]]));
  r.triangle = k;
  return r;
}

bool better(const ClosestPoint& a, const std::optional<ClosestPoint>& best) {
  return !best || a.distance2 < best->distance2 ||
         (a.distance2 == best->distance2 && a.triangle < best->triangle);
}

double box_distance2(const BBox& box, const Vec3d& p) {
  double d2 = 0;
  for (std::size_t k = 0; k < 3; ++k) {
    const double lo = box.lower[k], hi = box.upper[k];
    const double d = p[k] < lo ? lo - p[k] : (p[k] > hi ? p[k] - hi : 0.0);
    d2 += d * d;
  }
  return d2;
}

// A box is skipped only when it is clearly farther than the best point: the slack covers the
// rounding of both squared distances, so a triangle exactly as near as the best is still
// tested and the tie rule sees it.
constexpr double kSlack = 1 + 1e-9;

}  // namespace

std::optional<ClosestPoint> MeshBvh::closest_point(
    const Vec3d& p, double max_distance, const std::function<bool(std::uint32_t)>& accept) const {
  std::optional<ClosestPoint> best;
  if (wide_.empty() || !is_finite(p) || !(max_distance >= 0)) return best;
  // Squared bound: the best distance so far, or the caller's limit.
  double bound = max_distance * max_distance * kSlack;
  struct Entry {
    std::uint32_t ref;
    double d2;
  };
  std::vector<Entry> stack;
  stack.reserve(128);
  stack.push_back({0, 0.0});  // the root node (always an inner wide node)
  std::array<Entry, kWideArity> children;
  while (!stack.empty()) {
    const Entry e = stack.back();
    stack.pop_back();
    if (e.d2 > bound) continue;
    if (wide_is_leaf(e.ref)) {
      const std::uint32_t first = wide_leaf_first(e.ref), count = wide_leaf_count(e.ref);
      const float* block = leaves_.data() + std::size_t(detail::kLeafWords) * first;
      for (std::uint32_t i = 0; i < count; ++i) {
        const std::uint32_t id = detail::leaf_triangle_id(block, count, i);
        if (accept && !accept(id)) continue;
        const ClosestPoint r = on_triangle(*mesh_, id, p);
        if (r.distance2 <= max_distance * max_distance && better(r, best)) {
          best = r;
          bound = std::min(bound, r.distance2 * kSlack);
        }
      }
      continue;
    }
    const WideNode& node = wide_.nodes[e.ref];
    int n = 0;
    for (int slot = 0; slot < kWideArity; ++slot) {
      if (!(node.valid & (1u << slot))) continue;
      const double d2 = box_distance2(node.child_box(slot), p);
      if (d2 <= bound) children[static_cast<std::size_t>(n++)] = {node.child[slot], d2};
    }
    // Farthest pushed first, so the nearest is opened next (insertion sort: at most eight).
    for (int a = 1; a < n; ++a)
      for (int b = a; b > 0 && children[b - 1].d2 < children[b].d2; --b)
        std::swap(children[b - 1], children[b]);
    for (int a = 0; a < n; ++a)
      stack.push_back(children[a]);
  }
  return best;
}

std::optional<ClosestPoint> closest_point_brute_force(
    const TriangleMesh& mesh, const Vec3d& p, double max_distance,
    const std::function<bool(std::uint32_t)>& accept) {
  std::optional<ClosestPoint> best;
  for (std::uint32_t k = 0; k < mesh.triangle_count(); ++k) {
    if (!triangle_usable(mesh, k) || (accept && !accept(k))) continue;
    const ClosestPoint r = on_triangle(mesh, k, p);
    if (r.distance2 <= max_distance * max_distance && better(r, best)) best = r;
  }
  return best;
}

}  // namespace sketch
