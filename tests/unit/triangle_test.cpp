// SPDX-License-Identifier: BSD-3-Clause
#include "sketch/geometry/triangle.h"

#include <gtest/gtest.h>

#include <random>

namespace sketch {
namespace {

TEST(Triangle, CramerAndWatertightAgreeInside) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  int hits = 0;
  for (int i = 0; i < 20000; ++i) {
    // Both tests see the same float-representable triangle and ray.
    const auto f = [&] { return static_cast<double>(static_cast<float>(u(rng))); };
    const Vec3d v0{f(), f(), f()}, v1{f(), f(), f()}, v2{f(), f(), f()};
    // Half the rays aim at a point inside the triangle, half anywhere.
    const Vec3d origin{u(rng) * 3, u(rng) * 3, 5};
    const double r1 = (u(rng) + 1) / 2, r2 = (u(rng) + 1) / 2 * (1 - r1);
    const Vec3d target = i % 2 ? v0 + (v1 - v0) * r1 + (v2 - v0) * r2 : Vec3d{u(rng), u(rng), 0};
    const RayD ray{origin, Vec3d(Vec3f(normalize(target - origin)))};
    const auto ref = intersect_cramer(ray, v0, v1, v2);
    TriangleHit h;
    const bool wt = intersect_watertight(WatertightRay(ray.to_float()), Vec3f(v0), Vec3f(v1),
                                         Vec3f(v2), 0.0f, 1e30f, h);
    // Away from the edges, and for rays that are not grazing (where barycentrics are
    // ill-conditioned), both must give the same answer and the same point.
    const double cosine = dot(normalize(cross(v1 - v0, v2 - v0)), normalize(ray.direction));
    if (ref && ref->b1 > 1e-4 && ref->b2 > 1e-4 && ref->b1 + ref->b2 < 1 - 1e-4 &&
        std::abs(cosine) > 0.05) {
      ASSERT_TRUE(wt);
      EXPECT_NEAR(h.t, ref->t, 1e-4 * ref->t);
      EXPECT_NEAR(h.b1, ref->b1, 1e-4);
      EXPECT_NEAR(h.b2, ref->b2, 1e-4);
      ++hits;
    } else if (!ref) {
      // Cramer misses: watertight may only hit on the boundary.
      if (wt) EXPECT_TRUE(h.b1 < 1e-4 || h.b2 < 1e-4 || h.b1 + h.b2 > 1 - 1e-4 || h.t < 1e-6);
    }
  }
  EXPECT_GT(hits, 1000);
}

TEST(Triangle, BarycentricsReconstructTheHitPoint) {
  const Vec3f v0{0, 0, 0}, v1{2, 0, 0}, v2{0, 3, 1};
  const Ray ray{{0.5f, 0.5f, 4}, {0, 0, -1}};
  TriangleHit h;
  ASSERT_TRUE(intersect_watertight(WatertightRay(ray), v0, v1, v2, 0, 100, h));
  const Vec3f p = v0 * (1 - h.b1 - h.b2) + v1 * h.b1 + v2 * h.b2;
  const Vec3f q = ray.at(h.t);
  EXPECT_NEAR(p.x, q.x, 1e-6);
  EXPECT_NEAR(p.y, q.y, 1e-6);
  EXPECT_NEAR(p.z, q.z, 1e-6);
}

TEST(Triangle, RespectsTheRayInterval) {
  const Vec3f v0{-1, -1, 0}, v1{1, -1, 0}, v2{0, 1, 0};
  const Ray ray{{0, 0, 2}, {0, 0, -1}};
  TriangleHit h;
  EXPECT_TRUE(intersect_watertight(WatertightRay(ray), v0, v1, v2, 0, 3, h));
  EXPECT_FLOAT_EQ(h.t, 2);
  EXPECT_FALSE(intersect_watertight(WatertightRay(ray), v0, v1, v2, 0, 1.5f, h));
  EXPECT_FALSE(intersect_watertight(WatertightRay(ray), v0, v1, v2, 2.5f, 9, h));
  // Behind the origin.
  const Ray away{{0, 0, 2}, {0, 0, 1}};
  EXPECT_FALSE(intersect_watertight(WatertightRay(away), v0, v1, v2, 0, 1e30f, h));
}

TEST(Triangle, BothFacesHit) {
  const Vec3f v0{-1, -1, 0}, v1{1, -1, 0}, v2{0, 1, 0};
  TriangleHit h;
  EXPECT_TRUE(intersect_watertight(WatertightRay({{0, 0, 2}, {0, 0, -1}}), v0, v1, v2, 0, 9, h));
  EXPECT_TRUE(intersect_watertight(WatertightRay({{0, 0, -2}, {0, 0, 1}}), v0, v1, v2, 0, 9, h));
}

TEST(Triangle, DegenerateTrianglesNeverHit) {
  TriangleHit h;
  const Ray ray{{0.5f, 0.0f, 1.0f}, {0, 0, -1}};
  // Collinear vertices, a repeated vertex, and a point.
  EXPECT_FALSE(intersect_watertight(WatertightRay(ray), {0, 0, 0}, {1, 0, 0}, {2, 0, 0}, 0, 9, h));
  EXPECT_FALSE(intersect_watertight(WatertightRay(ray), {0, 0, 0}, {1, 0, 0}, {1, 0, 0}, 0, 9, h));
  EXPECT_FALSE(
      intersect_watertight(WatertightRay(ray), {.5f, 0, 0}, {.5f, 0, 0}, {.5f, 0, 0}, 0, 9, h));
  // A ray lying in the triangle's plane.
  const Ray grazing{{-1, 0.2f, 0}, {1, 0, 0}};
  EXPECT_FALSE(
      intersect_watertight(WatertightRay(grazing), {0, 0, 0}, {1, 0, 0}, {0, 1, 0}, 0, 9, h));
}

// Rays aimed exactly at points of an edge shared by two triangles: the reference test's strict
// inequalities let some through both ("leaks"); the watertight test never does.
TEST(Triangle, CramerLeaksOnSharedEdgesWatertightDoesNot) {
  // Exactly on the edge x = 0.5 between two triangles of a square: Cramer's rule computes a
  // barycentric of exactly 0 for both, and its strict test rejects both.
  const Vec3f a{0.5f, 0, 0}, b{0.5f, 1, 0}, c{1, 0.5f, 0}, d{0, 0.5f, 0};
  int exact_leaks = 0;
  for (int k = 1; k < 64; ++k) {
    const Vec3f target{0.5f, k / 64.0f, 0};
    const Vec3f origin{0.25f * (k % 5), 0.125f * (k % 7), 2};
    const RayD rayd{Vec3d(origin), Vec3d(target - origin)};
    if (!intersect_cramer(rayd, Vec3d(a), Vec3d(b), Vec3d(c)) &&
        !intersect_cramer(rayd, Vec3d(b), Vec3d(a), Vec3d(d)))
      ++exact_leaks;
    TriangleHit h;
    const WatertightRay wr(Ray{origin, target - origin});
    EXPECT_TRUE(intersect_watertight(wr, a, b, c, 0, 1e30f, h) ||
                intersect_watertight(wr, b, a, d, 0, 1e30f, h));
  }
  EXPECT_EQ(exact_leaks, 63);

  std::mt19937 rng(11);
  std::uniform_real_distribution<float> u(-1, 1);
  int cramer_leaks = 0, watertight_leaks = 0;
  const int trials = 20000;
  for (int i = 0; i < trials; ++i) {
    // Shared edge a-b; c and d on either side.
    const Vec3f a{u(rng), u(rng), u(rng) * 0.1f}, b{u(rng), u(rng), u(rng) * 0.1f};
    const Vec3f mid = (a + b) * 0.5f;
    const Vec3f side = cross(b - a, Vec3f{0, 0, 1});
    const Vec3f c = mid + side, d = mid - side;
    const float s = (u(rng) + 1) * 0.5f;
    const Vec3f target = a + (b - a) * s;  // on the edge, as rounded in float
    const Vec3f origin{u(rng) * 2, u(rng) * 2, 3 + u(rng)};
    const Ray ray{origin, target - origin};
    const RayD rayd{Vec3d(origin), Vec3d(target - origin)};
    const bool c1 = intersect_cramer(rayd, Vec3d(a), Vec3d(b), Vec3d(c)).has_value();
    const bool c2 = intersect_cramer(rayd, Vec3d(b), Vec3d(a), Vec3d(d)).has_value();
    if (!c1 && !c2) ++cramer_leaks;
    TriangleHit h;
    const WatertightRay wr(ray);
    const bool w1 = intersect_watertight(wr, a, b, c, 0, 1e30f, h);
    const bool w2 = intersect_watertight(wr, b, a, d, 0, 1e30f, h);
    if (!w1 && !w2) ++watertight_leaks;
  }
  std::printf("edge-aimed rays: %d exact, %d random; Cramer leaks %d + %d, watertight 0 + %d\n", 63,
              trials, exact_leaks, cramer_leaks, watertight_leaks);
  EXPECT_EQ(watertight_leaks, 0);
}

// A fan of triangles around a vertex: a ray through the vertex hits at least one of them.
TEST(Triangle, VertexAimedRaysHitAFanTriangle) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> u(-1, 1);
  for (int i = 0; i < 5000; ++i) {
    const Vec3f center{u(rng), u(rng), u(rng) * 0.2f};
    Vec3f ring[7];
    for (int k = 0; k < 7; ++k) {
      const float a = 6.2831853f * (k + 0.3f * u(rng)) / 7;
      ring[k] = center + Vec3f{std::cos(a), std::sin(a), 0.3f * u(rng)};
    }
    const Vec3f origin{u(rng) * 3, u(rng) * 3, 4};
    const WatertightRay wr(Ray{origin, center - origin});
    bool any = false;
    TriangleHit h;
    for (int k = 0; k < 7; ++k)
      any = any || intersect_watertight(wr, center, ring[k], ring[(k + 1) % 7], 0, 1e30f, h);
    ASSERT_TRUE(any) << "trial " << i;
  }
}

}  // namespace
}  // namespace sketch
