// Ray/triangle intersection: the reference (Cramer's rule) and the production watertight test.
#pragma once

#include <cstdint>
#include <optional>

#include "sketch/ray.h"
#include "sketch/vec.h"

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
/// inside; degenerate (zero-area) triangles never hit. Both faces hit (no culling).
bool intersect_watertight(const WatertightRay& ray, const Vec3f& v0, const Vec3f& v1,
                          const Vec3f& v2, float t_min, float t_max, TriangleHit& hit);

}  // namespace sketch
