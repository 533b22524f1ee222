// SPDX-License-Identifier: GPL-3.0-or-later
// The reference the BVH is validated against: CGAL's AABB tree over the usable triangles of a
// mesh, with exact predicates (Exact_predicates_inexact_constructions_kernel) to decide every
// disagreement. CGAL stays behind this header: only exact_reference.cpp includes it, so only one
// translation unit pays CGAL's compile time.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "sketch/geometry/ray.h"
#include "sketch/mesh/mesh.h"

namespace sketch::validation {

/// CGAL's closest intersection: t along the ray as given (p = o + t d, d not normalised) and the
/// triangle id in mesh order.
struct ReferenceHit {
  double t;
  std::uint32_t triangle;
};

/// What the exact predicates say about a ray under tiny parallel translations of it.
enum class Robustness {
  robust,   ///< the ray and all its translations by delta agree
  grazing,  ///< some translation disagrees: the answer depends on rounding (silhouettes, rims,
            ///< rays in the plane of a triangle)
};

class ExactReference {
 public:
  /// Holds the usable triangles of `mesh` (sketch::triangle_usable): degenerate triangles are
  /// never hit by sketch by design, so they are left out of the reference as well.
  explicit ExactReference(const TriangleMesh& mesh);
  ~ExactReference();
  ExactReference(const ExactReference&) = delete;
  ExactReference& operator=(const ExactReference&) = delete;

  /// CGAL AABB_tree::first_intersection (EPICK: exact decisions, double constructions).
  std::optional<ReferenceHit> first_intersection(const Ray& ray) const;

  /// Exactly: does the ray {o + t d, t >= 0} meet any usable triangle?
  bool hits_any(const Ray& ray) const;
  /// Exactly: does the ray meet usable triangle k?
  bool hits_triangle(const Ray& ray, std::uint32_t k) const;

  /// Does the exact answer of hits_any survive translating the ray by `delta` (world units) in
  /// sixteen directions perpendicular to it and, for a hit, sixteen directions in the plane of
  /// the nearest triangle it meets? (Directions at an odd phase, so that they do not line up
  /// with axis-aligned or 45-degree mesh features.)
  Robustness hits_any_robustness(const Ray& ray, double delta) const;
  /// Is there, robustly, a surface before t_end? The segment [o, o + t_end d] and its
  /// translations by delta (as in hits_any_robustness) all exactly meet some usable triangle.
  bool hits_before_robustly(const Ray& ray, double t_end, double delta) const;

  /// Every usable triangle the ray exactly meets, nearest first: t (double, along the ray as
  /// given) and whether the ray passes strictly inside it (exact orientations), not through one
  /// of its edges or vertices.
  struct Touch {
    std::uint32_t triangle;
    double t;
    bool interior;
  };
  std::vector<Touch> touches(const Ray& ray) const;

  /// Exactly: do c0 and c1 lie strictly on opposite sides of the plane through the ray origin
  /// and the edge (a, b)? For a ray through that edge, this is the ray crossing the surface there
  /// rather than grazing a fold.
  static bool opposite_sides(const Ray& ray, const Vec3f& a, const Vec3f& b, const Vec3f& c0,
                             const Vec3f& c1);

  /// Exactly: the orientation of the tetrahedron (o, a, b, c): +1, -1, or 0 when coplanar. For
  /// a triangle (a, b, c) seen from o, the sign says which of its faces o sees.
  static int orientation(const Vec3f& o, const Vec3f& a, const Vec3f& b, const Vec3f& c);

  std::size_t usable_triangles() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Translation size used by the robustness rule, for a hit at `distance` from the ray origin.
/// The float watertight test works on vertices relative to the origin and sheared, each step
/// rounding once: it answers exactly for a mesh whose vertices moved by a few float ulps of that
/// distance (2^-24 = 6e-8 each). 1e-6 of the distance bounds that with a wide margin.
inline double rounding_delta(double distance) {
  return 1e-6 * distance;
}

}  // namespace sketch::validation
