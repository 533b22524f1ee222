// SPDX-License-Identifier: BSD-3-Clause
#include "sketch/geometry/bbox.h"

#include <gtest/gtest.h>

#include <random>

namespace sketch {
namespace {

TEST(BBox, GrowAndArea) {
  BBox b;
  EXPECT_TRUE(b.empty());
  EXPECT_EQ(b.half_area(), 0);
  b.grow(Vec3f{0, 0, 0});
  b.grow(Vec3f{1, 2, 3});
  EXPECT_FALSE(b.empty());
  EXPECT_FLOAT_EQ(b.area(), 2 * (2 + 6 + 3));
  EXPECT_EQ(b.center(), (Vec3f{0.5f, 1, 1.5f}));
}

TEST(BBox, SlabTestAgreesWithGeometry) {
  const BBox box{{-1, -1, -1}, {1, 1, 1}};
  float t;
  EXPECT_TRUE(slab_test(box, SlabRay({{-5, 0, 0}, {1, 0, 0}}), 0, 100, t));
  EXPECT_FLOAT_EQ(t, 4);
  EXPECT_FALSE(slab_test(box, SlabRay({{-5, 2, 0}, {1, 0, 0}}), 0, 100, t));
  EXPECT_FALSE(slab_test(box, SlabRay({{-5, 0, 0}, {-1, 0, 0}}), 0, 100, t));
  EXPECT_FALSE(slab_test(box, SlabRay({{-5, 0, 0}, {1, 0, 0}}), 0, 3.9f, t));
  // Origin inside: entry clamps to t_min.
  EXPECT_TRUE(slab_test(box, SlabRay({{0, 0, 0}, {0, 1, 0}}), 0, 100, t));
  EXPECT_EQ(t, 0);
}

TEST(BBox, RaysOnAFaceAreNotCulled) {
  // Direction components of zero give infinite inverses, and origins on the boundary give
  // 0 * inf; the test must still keep rays that travel inside the face.
  const BBox box{{0, 0, 0}, {1, 1, 1}};
  float t;
  EXPECT_TRUE(slab_test(box, SlabRay({{-1, 0, 0.5f}, {1, 0, 0}}), 0, 100, t));
  EXPECT_TRUE(slab_test(box, SlabRay({{-1, 1, 1}, {1, 0, 0}}), 0, 100, t));
  EXPECT_TRUE(slab_test(box, SlabRay({{0.5f, 0.5f, 3}, {0, 0, -1}}), 0, 100, t));
  // A flat box (a triangle in z = 0) seen edge-on or straight on.
  const BBox flat{{0, 0, 0}, {1, 1, 0}};
  EXPECT_TRUE(slab_test(flat, SlabRay({{0.5f, 0.5f, 1}, {0, 0, -1}}), 0, 100, t));
  EXPECT_TRUE(slab_test(flat, SlabRay({{-1, 0.5f, 0}, {1, 0, 0}}), 0, 100, t));
}

TEST(BBox, ConservativeForRaysAimedAtCorners) {
  std::mt19937 rng(1);
  std::uniform_real_distribution<float> u(-10, 10);
  for (int i = 0; i < 100000; ++i) {
    const BBox box{{u(rng), u(rng), u(rng)}, {0, 0, 0}};
    BBox b;
    b.grow(box.lower);
    b.grow(Vec3f{u(rng), u(rng), u(rng)});
    const Vec3f corner = b.upper;
    const Vec3f origin{u(rng) * 3, u(rng) * 3, u(rng) * 3};
    float t;
    ASSERT_TRUE(slab_test(b, SlabRay({origin, corner - origin}), 0, 2, t)) << i;
  }
}

}  // namespace
}  // namespace sketch
