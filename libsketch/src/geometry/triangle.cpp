// SPDX-License-Identifier: BSD-3-Clause
#include "sketch/geometry/triangle.h"

#include <cmath>
#include <utility>

namespace sketch {
namespace {

double det3(const Vec3d& a, const Vec3d& b, const Vec3d& c) {
  return dot(a, cross(b, c));
}

}  // namespace

std::optional<TriangleHitD> intersect_cramer(const RayD& ray, const Vec3d& v0, const Vec3d& v1,
                                             const Vec3d& v2) {
  // Columns of the system matrix and its right-hand side.
  const Vec3d e1 = v1 - v0;
  const Vec3d e2 = v2 - v0;
  const Vec3d nd = -ray.direction;
  const Vec3d rhs = ray.origin - v0;
  const double det = det3(e1, e2, nd);
  if (det == 0) return std::nullopt;
  const double b1 = det3(rhs, e2, nd) / det;
  const double b2 = det3(e1, rhs, nd) / det;
  const double t = det3(e1, e2, rhs) / det;
  if (!(b1 > 0 && b2 > 0 && b1 + b2 < 1 && t > 0)) return std::nullopt;
  return TriangleHitD{t, b1, b2};
}

WatertightRay::WatertightRay(const Ray& ray) : origin(ray.origin) {
  const Vec3f d = ray.direction;
  kz = max_dimension(abs(d));
  kx = (kz + 1) % 3;
  ky = (kx + 1) % 3;
  // Keep the winding of the sheared triangle consistent with the sign of the dominant axis.
  if (d[kz] < 0) std::swap(kx, ky);
  sx = d[kx] / d[kz];
  sy = d[ky] / d[kz];
  sz = 1.0f / d[kz];
}

bool intersect_watertight(const WatertightRay& ray, const Vec3f& v0, const Vec3f& v1,
                          const Vec3f& v2, float t_min, float t_max, TriangleHit& hit) {
  return detail::watertight(ray, v0, v1, v2, t_min, t_max, hit);
}

}  // namespace sketch
