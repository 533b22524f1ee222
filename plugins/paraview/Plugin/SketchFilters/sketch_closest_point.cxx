#include "sketch_closest_point.h"

#include <algorithm>
#include <limits>

namespace sketchpv {

using sketch::Vec3d;

NearestPoint closest_on_triangle(const Vec3d& p, const Vec3d& a, const Vec3d& b, const Vec3d& c) {
  // Barycentric (u, v) of the answer is (b1, b2): point = a + b1 (b - a) + b2 (c - a).
  const Vec3d ab = b - a, ac = c - a, ap = p - a;
  double b1 = 0, b2 = 0;
  const double d1 = dot(ab, ap), d2 = dot(ac, ap);
  const Vec3d bp = p - b;
  const double d3 = dot(ab, bp), d4 = dot(ac, bp);
  const Vec3d cp = p - c;
  const double d5 = dot(ab, cp), d6 = dot(ac, cp);
  // Signed areas (times 2) of the sub-triangles opposite each vertex, in the plane's terms.
  const double vc = d1 * d4 - d3 * d2;
  const double vb = d5 * d2 - d1 * d6;
  const double va = d3 * d6 - d5 * d4;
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
  NearestPoint r;
  r.b1 = b1;
  r.b2 = b2;
  r.point = a + ab * b1 + ac * b2;
  const Vec3d d = r.point - p;
  r.distance2 = dot(d, d);
  return r;
}

namespace {

double box_distance2(const sketch::BBox& box, const Vec3d& p) {
  double d2 = 0;
  for (std::size_t k = 0; k < 3; ++k) {
    const double lo = box.lower[k], hi = box.upper[k];
    const double d = p[k] < lo ? lo - p[k] : (p[k] > hi ? p[k] - hi : 0.0);
    d2 += d * d;
  }
  return d2;
}

NearestPoint on_triangle(const sketch::TriangleMesh& mesh, std::uint32_t k, const Vec3d& p) {
  const auto& t = mesh.triangles[k];
  NearestPoint r = closest_on_triangle(p, Vec3d(mesh.positions[t[0]]), Vec3d(mesh.positions[t[1]]),
                                       Vec3d(mesh.positions[t[2]]));
  r.triangle = k;
  return r;
}

bool better(const NearestPoint& a, const std::optional<NearestPoint>& best) {
  return !best || a.distance2 < best->distance2 ||
         (a.distance2 == best->distance2 && a.triangle < best->triangle);
}

// A box is skipped only when it is clearly farther than the best point: the slack covers the
// rounding of both distances, so a triangle exactly as near as the best is always tested and
// the tie rule sees it.
constexpr double kSlack = 1 + 1e-9;

}  // namespace

/// The answer in world coordinates, for a search made in the mesh's own frame.
std::optional<NearestPoint> to_world(std::optional<NearestPoint> r, const Vec3d& origin) {
  if (r) r->point += origin;
  return r;
}

std::optional<NearestPoint> nearest_point(const sketch::MeshBvh& bvh, const Vec3d& world) {
  const sketch::Bvh& tree = bvh.bvh();
  const sketch::TriangleMesh& mesh = bvh.mesh();
  // Searched in the mesh's own frame (a georeferenced scan's origin taken off in double).
  const Vec3d p = world - mesh.origin;
  std::optional<NearestPoint> best;
  if (tree.empty()) return best;
  struct Entry {
    std::uint32_t node;
    double d2;
  };
  std::vector<Entry> stack;
  stack.reserve(64);
  stack.push_back({0, box_distance2(tree.nodes[0].box, p)});
  while (!stack.empty()) {
    const Entry e = stack.back();
    stack.pop_back();
    if (best && e.d2 > best->distance2 * kSlack) continue;
    const sketch::BvhNode& n = tree.nodes[e.node];
    if (n.is_leaf()) {
      for (std::uint32_t i = n.first; i < n.first + n.count; ++i) {
        const NearestPoint r = on_triangle(mesh, tree.primitive_indices[i], p);
        if (better(r, best)) best = r;
      }
      continue;
    }
    const Entry left{n.first, box_distance2(tree.nodes[n.first].box, p)};
    const Entry right{n.first + 1, box_distance2(tree.nodes[n.first + 1].box, p)};
    // The nearer child is popped first.
    if (left.d2 <= right.d2) {
      stack.push_back(right);
      stack.push_back(left);
    } else {
      stack.push_back(left);
      stack.push_back(right);
    }
  }
  return to_world(best, mesh.origin);
}

std::optional<NearestPoint> nearest_point_brute_force(const sketch::TriangleMesh& mesh,
                                                      const Vec3d& world) {
  const Vec3d p = world - mesh.origin;
  std::optional<NearestPoint> best;
  for (std::size_t k = 0; k < mesh.triangle_count(); ++k) {
    if (!sketch::triangle_usable(mesh, k)) continue;
    const NearestPoint r = on_triangle(mesh, static_cast<std::uint32_t>(k), p);
    if (better(r, best)) best = r;
  }
  return to_world(best, mesh.origin);
}

}  // namespace sketchpv
