// SPDX-License-Identifier: BSD-3-Clause
// The Close command (close_stroke): an open stroke of one piece closes on the surface; a stroke
// in pieces, one closed already, or one whose ends a hole separates is refused, unchanged.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <memory>
#include <numbers>
#include <vector>

#include "../test_meshes.h"
#include "sketch/strokes/drawn_stroke.h"

namespace sketch {
namespace {

struct SphereView {
  Scene scene;
  Camera camera;
  SphereView() {
    scene.add_mesh(std::make_shared<TriangleMesh>(testing::uv_sphere(32, 64)));
    camera.position = {0.3, 0.2, 5};
    camera.viewport_width = 400;
    camera.viewport_height = 300;
  }
  /// Three quarters of a circle on the screen, on the sphere.
  Stroke arc(double turn) const {
    Stroke s;
    s.camera = camera;
    for (int i = 0; i < 90; ++i) {
      const double a = 2 * std::numbers::pi * turn * i / 90;
      s.samples.push_back({200 + 70 * std::cos(a), 150 + 70 * std::sin(a), 0.7, 0, 0, 0.01 * i});
    }
    return s;
  }
};

TEST(CloseCommand, ClosesAnOpenStrokeOnTheSurface) {
  const SphereView v;
  DrawnStroke drawn = draw_stroke(v.scene, v.arc(0.75));
  ASSERT_FALSE(drawn.closed);
  const double open_length = drawn.paths[0].length();
  const std::size_t open_segments = drawn.curve.segments.size();
  close_stroke(drawn, v.scene);
  EXPECT_TRUE(drawn.closed);
  ASSERT_EQ(drawn.paths.size(), 1u);
  EXPECT_TRUE(drawn.paths[0].closed);
  // The join walks a quarter circle more on the sphere.
  EXPECT_GT(drawn.paths[0].length(), open_length * 1.2);
  EXPECT_EQ(drawn.curve.segments.size(), open_segments + 1);
  EXPECT_EQ(drawn.curve.segments.back().curve.p[3], drawn.curve.segments.front().curve.p[0]);
  // Refitting keeps it closed, as a drawn closed stroke.
  const Curve3D curve = drawn.curve;
  refit(drawn);
  EXPECT_EQ(drawn.curve, curve);
  // Closing twice is refused, and changes nothing.
  const DrawnStroke closed = drawn;
  EXPECT_THROW(close_stroke(drawn, v.scene), std::invalid_argument);
  EXPECT_EQ(drawn.paths, closed.paths);
}

TEST(CloseCommand, RefusesAStrokeInPiecesUnchanged) {
  const SphereView v;
  Stroke s = v.arc(0.75);
  // A run of samples off the sphere splits it in two.
  for (int i = 30; i < 40; ++i)
    s.samples[i].x = 5;
  DrawnStroke drawn = draw_stroke(v.scene, s);
  ASSERT_EQ(drawn.paths.size(), 2u);
  const auto paths = drawn.paths;
  try {
    close_stroke(drawn, v.scene);
    ADD_FAILURE() << "closed a stroke in two pieces";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "the stroke is in 2 pieces; only a stroke in one piece can close");
  }
  EXPECT_FALSE(drawn.closed);
  EXPECT_EQ(drawn.paths, paths);
}

}  // namespace
}  // namespace sketch
