// SPDX-License-Identifier: BSD-3-Clause
#include "sketch/camera/camera.h"

#include <gtest/gtest.h>

#include <random>
#include <stdexcept>

namespace sketch {
namespace {

Camera random_camera(std::mt19937& rng, bool parallel) {
  std::uniform_real_distribution<double> u(-1, 1);
  Camera c;
  c.position = {u(rng) * 10, u(rng) * 10, u(rng) * 10};
  c.focal_point = {u(rng), u(rng), u(rng)};
  c.view_up = {u(rng), u(rng), u(rng)};
  c.view_angle = 10 + 60 * (u(rng) + 1);
  c.parallel_projection = parallel;
  c.parallel_scale = 0.5 + (u(rng) + 1) * 3;
  c.viewport_width = 200 + 600 * (u(rng) + 1);
  c.viewport_height = 200 + 400 * (u(rng) + 1);
  return c;
}

TEST(Camera, CentreRayLooksAtTheFocalPoint) {
  Camera c;
  c.position = {1, 2, 3};
  c.focal_point = {4, 6, 3};
  c.viewport_width = 640;
  c.viewport_height = 480;
  const RayD r = c.ray(320, 240);
  EXPECT_NEAR(r.direction.x, 0.6, 1e-12);
  EXPECT_NEAR(r.direction.y, 0.8, 1e-12);
  EXPECT_NEAR(r.direction.z, 0.0, 1e-12);
  EXPECT_EQ(r.origin, c.position);
}

TEST(Camera, TopEdgeRayIsHalfTheViewAngleUp) {
  Camera c;  // looks down -z from (0,0,1), up = +y
  c.view_angle = 40;
  const RayD top = c.ray(150, 300);
  const double angle = std::atan2(top.direction.y, -top.direction.z) * 180 / 3.14159265358979;
  EXPECT_NEAR(angle, 20, 1e-9);
  // Display y grows upwards and x to the right.
  EXPECT_GT(c.ray(150, 299).direction.y, 0);
  EXPECT_GT(c.ray(299, 150).direction.x, 0);
}

TEST(Camera, DisplayRoundTrip) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0, 1);
  for (bool parallel : {false, true}) {
    for (int i = 0; i < 1000; ++i) {
      const Camera c = random_camera(rng, parallel);
      const double x = u(rng) * c.viewport_width, y = u(rng) * c.viewport_height;
      const RayD r = c.ray(x, y);
      EXPECT_NEAR(length(r.direction), 1.0, 1e-12);
      const Vec3d p = r.at(0.5 + 10 * u(rng));
      const Vec3d d = c.to_display(p);
      EXPECT_NEAR(d.x, x, 1e-6 * c.viewport_width);
      EXPECT_NEAR(d.y, y, 1e-6 * c.viewport_height);
    }
  }
}

TEST(Camera, ParallelRaysShareTheViewDirection) {
  std::mt19937 rng(4);
  const Camera c = random_camera(rng, true);
  const RayD a = c.ray(0, 0), b = c.ray(c.viewport_width, c.viewport_height);
  EXPECT_NEAR(dot(a.direction, b.direction), 1.0, 1e-12);
  // Opposite corners are 2*scale apart vertically and 2*scale*aspect horizontally.
  const Camera::Frame f = c.frame();
  EXPECT_NEAR(dot(b.origin - a.origin, f.v), 2 * c.parallel_scale, 1e-9);
  EXPECT_NEAR(dot(b.origin - a.origin, f.u),
              2 * c.parallel_scale * c.viewport_width / c.viewport_height, 1e-9);
}

TEST(Camera, PixelFootprintIsTheDistanceBetweenNeighbourPixels) {
  std::mt19937 rng(5);
  for (bool parallel : {false, true}) {
    const Camera c = random_camera(rng, parallel);
    const double depth = 7.0;
    const double cx = c.viewport_width / 2, cy = c.viewport_height / 2;
    const RayD a = c.ray(cx, cy), b = c.ray(cx, cy + 1);
    const Vec3d w = c.frame().w;
    const Vec3d pa = a.at((depth - dot(a.origin - c.position, w)) / dot(a.direction, w));
    const Vec3d pb = b.at((depth - dot(b.origin - c.position, w)) / dot(b.direction, w));
    EXPECT_NEAR(length(pb - pa), c.pixel_footprint(depth), 1e-6 * c.pixel_footprint(depth));
  }
}

TEST(Camera, ValidateNamesTheBadField) {
  Camera c;
  EXPECT_NO_THROW(c.validate());
  c.view_up = {0, 0, 1};  // parallel to the view direction
  EXPECT_THROW(c.validate(), std::invalid_argument);
  c = Camera{};
  c.viewport_width = 0;
  try {
    c.validate();
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("viewport"), std::string::npos);
  }
  c = Camera{};
  c.focal_point = c.position;
  EXPECT_THROW(c.validate(), std::invalid_argument);
}

}  // namespace
}  // namespace sketch
