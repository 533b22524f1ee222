// SPDX-License-Identifier: BSD-3-Clause
#include "sketch/geometry/bbox.h"

namespace sketch {

SlabRay::SlabRay(const Ray& ray) : origin(ray.origin) {
  for (int a = 0; a < 3; ++a) {
    // 1/±0 gives ±inf, which the slab test handles; see slab_test.
    inv_direction[a] = 1.0f / ray.direction[a];
    negative[a] = std::signbit(ray.direction[a]) ? 1u : 0u;
  }
}

bool slab_test(const BBox& box, const SlabRay& ray, float t_min, float t_max, float& t_entry) {
  float t_near = t_min;
  float t_far = t_max;
  for (int a = 0; a < 3; ++a) {
    const float lo = ray.negative[a] ? box.upper[a] : box.lower[a];
    const float hi = ray.negative[a] ? box.lower[a] : box.upper[a];
    const float t0 = (lo - ray.origin[a]) * ray.inv_direction[a];
    const float t1 = (hi - ray.origin[a]) * kSlabFarGrowth * ray.inv_direction[a];
    // Written so that a NaN (0 * inf: a ray parallel to this slab starting on its boundary)
    // leaves the interval unchanged, i.e. the slab does not cull the ray.
    t_near = t0 > t_near ? t0 : t_near;
    t_far = t1 < t_far ? t1 : t_far;
  }
  t_entry = t_near;
  return t_near <= t_far;
}

}  // namespace sketch
