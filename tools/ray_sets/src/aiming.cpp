// SPDX-License-Identifier: GPL-3.0-or-later
#include "aiming.h"

#include <cmath>
#include <numbers>

namespace sketch::rays::detail {
namespace {

/// True when o + 1 * d is exactly `target`: each float subtraction target - o was exact (the
/// difference of two floats is exact in double for the magnitudes used here).
bool exact_through(const Vec3f& target, const Vec3f& o, const Vec3f& d) {
  for (int i = 0; i < 3; ++i)
    if (double(target[i]) - double(o[i]) != double(d[i])) return false;
  return true;
}

/// The ray from `origin` to `target`, nudging the origin when that makes the ray meet the
/// target exactly. Returns whether it does.
bool aim(const Vec3d& origin, const Vec3f& target, Ray& ray) {
  const Vec3f o(origin);
  const Vec3f d = target - o;
  ray = Ray{o, d};
  if (exact_through(target, o, d)) return true;
  const Vec3f o2 = target - d;
  const Vec3f d2 = target - o2;
  if (!exact_through(target, o2, d2) || d2 == Vec3f{}) return false;
  ray = Ray{o2, d2};
  return true;
}

Vec3d aimed_origin(Sampler& s, const Sphere& sphere, const Vec3f& target, const Vec3d& normal) {
  if (s.coin()) return sphere.center + s.unit_vector() * (1.5 * sphere.radius);
  const Vec3d n = s.coin() ? normal : -normal;
  const double dist = sphere.radius * std::exp(s.uniform(std::log(0.01), std::log(1.0)));
  return Vec3d(target) + s.in_cone(n, 75.0 * std::numbers::pi / 180.0) * dist;
}

}  // namespace

bool append_aimed_ray(Sampler& s, const Sphere& sphere, const Vec3f& target, const Vec3d& normal,
                      RaySet& set) {
  Ray ray;
  const bool exact = aim(aimed_origin(s, sphere, target, normal), target, ray);
  if (ray.direction == Vec3f{}) return false;
  set.exact_through += exact ? 1 : 0;
  set.rays.push_back(ray);
  set.targets.push_back(Vec3d(target));
  return true;
}

}  // namespace sketch::rays::detail
