// SPDX-License-Identifier: BSD-3-Clause
// Axis-aligned bounding boxes and the ray/box slab test used by BVH traversal.
#pragma once

#include <cstdint>
#include <limits>

#include "sketch/geometry/ray.h"
#include "sketch/geometry/vec.h"

namespace sketch {

struct BBox {
  Vec3f lower{std::numeric_limits<float>::infinity(), std::numeric_limits<float>::infinity(),
              std::numeric_limits<float>::infinity()};
  Vec3f upper{-std::numeric_limits<float>::infinity(), -std::numeric_limits<float>::infinity(),
              -std::numeric_limits<float>::infinity()};

  static BBox of_point(const Vec3f& p) { return {p, p}; }

  bool empty() const { return lower.x > upper.x || lower.y > upper.y || lower.z > upper.z; }
  void grow(const Vec3f& p) {
    lower = min(lower, p);
    upper = max(upper, p);
  }
  void grow(const BBox& b) {
    lower = min(lower, b.lower);
    upper = max(upper, b.upper);
  }
  Vec3f diagonal() const { return upper - lower; }
  Vec3f center() const { return (lower + upper) * 0.5f; }
  /// Surface area; 0 for an empty box (the SAH treats it as free).
  float half_area() const {
    if (empty()) return 0.0f;
    const Vec3f d = diagonal();
    return d.x * d.y + d.y * d.z + d.z * d.x;
  }
  float area() const { return 2.0f * half_area(); }
};

/// A box in world coordinates, in double: scene bounds and georeferenced meshes (BBox is the
/// BVH's float box in a mesh's own frame).
struct WorldBounds {
  Vec3d lower{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
              std::numeric_limits<double>::infinity()};
  Vec3d upper{-std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
              -std::numeric_limits<double>::infinity()};

  bool empty() const { return lower.x > upper.x || lower.y > upper.y || lower.z > upper.z; }
  void grow(const Vec3d& p) {
    lower = min(lower, p);
    upper = max(upper, p);
  }
  Vec3d center() const { return (lower + upper) * 0.5; }
  Vec3d diagonal() const { return upper - lower; }
};

/// A ray prepared for many slab tests: the inverse direction and its sign bits are computed once.
struct SlabRay {
  Vec3f origin;
  Vec3f inv_direction;
  std::uint32_t negative[3]{};  // 1 where the direction component is negative

  explicit SlabRay(const Ray& ray);
};

/// Growth of the far slab distance that keeps the test conservative.
///
/// Each of the three operations in (bound - origin) * inv_direction rounds once, so the computed
/// t is within gamma(3) = 3u/(1-3u) of the exact one (pbrt-v4, "Robust Spawned Ray Origins" and
/// Bounds3::IntersectP). Growing t_far by 1 + 2*gamma(3) guarantees that a ray that exactly
/// touches a box is never culled by rounding. The watertight triangle test is only watertight if
/// the traversal never drops a box the ray really enters, which is why the box test must err on
/// the side of "hit".
inline constexpr float kSlabFarGrowth =
    1.0f + 2.0f * (3.0f * 5.96046448e-08f) / (1.0f - 3.0f * 5.96046448e-08f);

/// Conservative ray/box test. On a hit, t_entry is where the ray enters (clamped to t_min).
/// A zero direction component gives an infinite inverse; 0 * inf is avoided by construction of
/// inv_direction (see SlabRay), so rays parallel to a slab behave correctly.
bool slab_test(const BBox& box, const SlabRay& ray, float t_min, float t_max, float& t_entry);

}  // namespace sketch
