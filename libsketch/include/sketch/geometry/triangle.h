// SPDX-License-Identifier: BSD-3-Clause
// Ray/triangle intersection: the reference (Cramer's rule) and the production watertight test.
#pragma once

#include <cstdint>
#include <optional>

#include "sketch/geometry/ray.h"
#include "sketch/geometry/vec.h"

namespace sketch {

/// Where a ray meets a triangle: p = (1 - b1 - b2) v0 + b1 v1 + b2 v2 = origin + t direction.
struct TriangleHit {
  float t;
  float b1;
  float b2;
};

struct TriangleHitD {
  double t;
  double b1;
  double b2;
};

/// Reference implementation, kept to document and test the maths, never used in production.
///
/// The ray o + t d meets the triangle where o + t d = v0 + b1 (v1 - v0) + b2 (v2 - v0), i.e.
/// the 3x3 linear system [e1 e2 -d] (b1 b2 t)^T = o - v0 with e1 = v1 - v0, e2 = v2 - v0,
/// solved by Cramer's rule. Accepts strictly inside: b1 > 0, b2 > 0, b1 + b2 < 1, t > 0.
/// Because each triangle is tested on its own with strict inequalities and rounding, a ray
/// through a shared edge can miss both neighbours: it "leaks" (see tests/unit/triangle_test).
std::optional<TriangleHitD> intersect_cramer(const RayD& ray, const Vec3d& v0, const Vec3d& v1,
                                             const Vec3d& v2);

/// A ray prepared for the watertight test (Woop, Benthin, Wald, "Watertight Ray/Triangle
/// Intersection", JCGT 2(1), 2013): the ray is sheared so that it points along +z; the
/// permutation and shear depend only on the ray and are computed once.
struct WatertightRay {
  Vec3f origin;
  int kx, ky, kz;    ///< axis permutation, kz the dominant direction axis
  float sx, sy, sz;  ///< shear constants
  explicit WatertightRay(const Ray& ray);
};

/// Watertight test: a ray through an edge or vertex shared by triangles hits at least one of
/// them, whatever the rounding. Edge functions that round to exactly zero are recomputed in
/// double, as the paper prescribes. Accepts t in (t_min, t_max); edges and vertices count as
/// inside. Both faces hit (no culling). A zero-area triangle can still report a hit through
/// rounding (collinear vertices seen edge-on): callers exclude such triangles first, as MeshBvh
/// and closest_hit_brute_force do with triangle_usable().
bool intersect_watertight(const WatertightRay& ray, const Vec3f& v0, const Vec3f& v1,
                          const Vec3f& v2, float t_min, float t_max, TriangleHit& hit);

namespace detail {

/// The body of intersect_watertight, inline for the BVH leaves (the same arithmetic, so the
/// same answers bit for bit).
inline bool watertight(const WatertightRay& ray, const Vec3f& v0, const Vec3f& v1, const Vec3f& v2,
                       float t_min, float t_max, TriangleHit& hit) {
  // Vertices relative to the ray origin, sheared so the ray runs along +z through (0, 0).
  const float a[3] = {v0.x - ray.origin.x, v0.y - ray.origin.y, v0.z - ray.origin.z};
  const float b[3] = {v1.x - ray.origin.x, v1.y - ray.origin.y, v1.z - ray.origin.z};
  const float c[3] = {v2.x - ray.origin.x, v2.y - ray.origin.y, v2.z - ray.origin.z};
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
  if (u == 0.0f || v == 0.0f || w == 0.0f) [[unlikely]] {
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

}  // namespace detail

}  // namespace sketch
