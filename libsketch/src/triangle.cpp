#include "sketch/triangle.h"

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
  // Vertices relative to the ray origin, sheared so the ray runs along +z through (0, 0).
  const Vec3f a = v0 - ray.origin;
  const Vec3f b = v1 - ray.origin;
  const Vec3f c = v2 - ray.origin;
  const float ax = a[ray.kx] - ray.sx * a[ray.kz];
  const float ay = a[ray.ky] - ray.sy * a[ray.kz];
  const float bx = b[ray.kx] - ray.sx * b[ray.kz];
  const float by = b[ray.ky] - ray.sy * b[ray.kz];
  const float cx = c[ray.kx] - ray.sx * c[ray.kz];
  const float cy = c[ray.ky] - ray.sy * c[ray.kz];

  // Scaled barycentrics: 2D edge functions of the projected triangle at the origin.
  float u = cx * by - cy * bx;
  float v = ax * cy - ay * cx;
  float w = bx * ay - by * ax;
  if (u == 0.0f || v == 0.0f || w == 0.0f) {
    // The sign of an edge function that rounds to zero is undecided in float; in double the
    // products of floats are exact, so the sign is right and shared edges cannot leak.
    u = static_cast<float>(double(cx) * double(by) - double(cy) * double(bx));
    v = static_cast<float>(double(ax) * double(cy) - double(ay) * double(cx));
    w = static_cast<float>(double(bx) * double(ay) - double(by) * double(ax));
  }
  if ((u < 0 || v < 0 || w < 0) && (u > 0 || v > 0 || w > 0)) return false;
  const float det = u + v + w;
  if (det == 0.0f) return false;

  const float az = ray.sz * a[ray.kz];
  const float bz = ray.sz * b[ray.kz];
  const float cz = ray.sz * c[ray.kz];
  const float t_scaled = u * az + v * bz + w * cz;
  // Compare t against the range without dividing, keeping the sign of det.
  const float sign = det < 0 ? -1.0f : 1.0f;
  const float ts = t_scaled * sign;
  const float ds = det * sign;
  if (!(ts > t_min * ds) || !(ts < t_max * ds)) return false;

  const float inv_det = 1.0f / det;
  hit.t = t_scaled * inv_det;
  hit.b1 = v * inv_det;
  hit.b2 = w * inv_det;
  return true;
}

}  // namespace sketch
