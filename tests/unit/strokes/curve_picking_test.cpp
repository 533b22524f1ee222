// SPDX-License-Identifier: BSD-3-Clause
// Picking a stroke under the pointer (Select and Erase): stroke_under_pointer on curves whose
// display distance from the pick is known by construction.
#include <gtest/gtest.h>

#include <vector>

#include "sketch/strokes/curve_picking.h"

namespace sketch {
namespace {

/// Parallel view down -z of 400 x 300 pixels showing 4 x 3 world units: display x = 200 + 100 X,
/// display y = 150 + 100 Y for a world point (X, Y, z < 5).
Camera hundred_pixels_a_unit() {
  return {.position = {0, 0, 5},
          .parallel_projection = true,
          .parallel_scale = 1.5,
          .viewport_width = 400,
          .viewport_height = 300};
}

FittedSegment straight(const Vec3d& a, const Vec3d& b) {
  FittedSegment s;
  s.curve.p = {a, a + (b - a) / 3.0, a + (b - a) * (2.0 / 3.0), b};
  return s;
}

/// A stroke of one piece per pair of points: piece k is the straight segment pieces[k].
DrawnStroke stroke_of(const std::vector<std::pair<Vec3d, Vec3d>>& pieces, double width = 0.01) {
  DrawnStroke d;
  for (const auto& [a, b] : pieces) {
    d.curve.segments.push_back(straight(a, b));
    d.curve.piece_segments.push_back(1);
  }
  d.width = width;
  return d;
}

TEST(CurvePicking, PicksWithinTheRadiusOfTheCentreLineOnly) {
  const Camera view = hundred_pixels_a_unit();
  // Display (100, 150) to (300, 150).
  const std::vector<DrawnStroke> strokes{stroke_of({{{-1, 0, 0}, {1, 0, 0}}})};
  EXPECT_EQ(stroke_under_pointer(strokes, view, 200, 150, 8), 0u);
  EXPECT_EQ(stroke_under_pointer(strokes, view, 250, 157.9, 8), 0u);
  EXPECT_EQ(stroke_under_pointer(strokes, view, 250, 142.1, 8), 0u);
  // 8 pixels away is not within 8 pixels.
  EXPECT_EQ(stroke_under_pointer(strokes, view, 250, 158, 8), std::nullopt);
  EXPECT_EQ(stroke_under_pointer(strokes, view, 250, 158.1, 8), std::nullopt);
  // Past an end, the distance is to the end point: (306, 155) is sqrt(61) < 8 from (300, 150).
  EXPECT_EQ(stroke_under_pointer(strokes, view, 306, 155, 8), 0u);
  EXPECT_EQ(stroke_under_pointer(strokes, view, 306, 156, 8), std::nullopt);  // sqrt(72) > 8
  // The radius is in display pixels: a wider radius reaches farther.
  EXPECT_EQ(stroke_under_pointer(strokes, view, 250, 170, 20.5), 0u);
  EXPECT_EQ(stroke_under_pointer(strokes, view, 250, 170, 19.5), std::nullopt);
}

TEST(CurvePicking, TheStrokeWidthDoesNotWidenThePick) {
  const Camera view = hundred_pixels_a_unit();
  // Half a world unit wide: 50 pixels on screen, but only the centre line counts.
  const std::vector<DrawnStroke> strokes{stroke_of({{{-1, 0, 0}, {1, 0, 0}}}, 0.5)};
  EXPECT_EQ(stroke_under_pointer(strokes, view, 200, 160, 8), std::nullopt);
  EXPECT_EQ(stroke_under_pointer(strokes, view, 200, 157, 8), 0u);
}

TEST(CurvePicking, TheNearestStrokeWinsAndTiesGoToTheFirst) {
  const Camera view = hundred_pixels_a_unit();
  const auto at_y = [](double y) { return stroke_of({{{-1, y, 0}, {1, y, 0}}}); };
  // Display rows 150, 154 and 154 again: the pick at row 153 is 3 from the first, 1 from the
  // others.
  const std::vector<DrawnStroke> strokes{at_y(0), at_y(0.04), at_y(0.04)};
  EXPECT_EQ(stroke_under_pointer(strokes, view, 200, 153, 8), 1u);
  EXPECT_EQ(stroke_under_pointer(strokes, view, 200, 151, 8), 0u);
  // Exactly between the first and the second: the first.
  EXPECT_EQ(stroke_under_pointer(strokes, view, 200, 152, 8), 0u);
  // A stroke nearer on the screen but farther from the eye still wins: depth does not count.
  const std::vector<DrawnStroke> deep{stroke_of({{{-1, 0, 0}, {1, 0, 0}}}),
                                      stroke_of({{{-1, 0.04, -3}, {1, 0.04, -3}}})};
  EXPECT_EQ(stroke_under_pointer(deep, view, 200, 153, 8), 1u);
}

TEST(CurvePicking, PiecesAreNotJoinedAcrossTheirGaps) {
  const Camera view = hundred_pixels_a_unit();
  // Two pieces: display x 100..150 and 250..300 on row 150; the gap is 100 pixels wide.
  const std::vector<DrawnStroke> strokes{
      stroke_of({{{-1, 0, 0}, {-0.5, 0, 0}}, {{0.5, 0, 0}, {1, 0, 0}}})};
  EXPECT_EQ(stroke_under_pointer(strokes, view, 200, 150, 8), std::nullopt);
  EXPECT_EQ(stroke_under_pointer(strokes, view, 125, 152, 8), 0u);
  EXPECT_EQ(stroke_under_pointer(strokes, view, 275, 148, 8), 0u);
  EXPECT_EQ(stroke_under_pointer(strokes, view, 156, 150, 8), 0u);
}

TEST(CurvePicking, FollowsTheCurveAndIgnoresWhatIsBehindTheEye) {
  Camera view = hundred_pixels_a_unit();
  view.parallel_projection = false;
  // A quarter circle of radius 1 around the origin, as one Bézier: its display distance from
  // the centre is the same everywhere, so a pick near the circle finds it and one well inside
  // it does not.
  DrawnStroke arc;
  constexpr double k = 0.5522847498;  // the quarter circle's handle length
  arc.curve.segments.push_back({{{Vec3d{1, 0, 0}, {1, k, 0}, {k, 1, 0}, {0, 1, 0}}}});
  arc.curve.piece_segments.push_back(1);
  const std::vector<DrawnStroke> strokes{arc};
  const Vec3d mid = view.to_display({std::sqrt(0.5), std::sqrt(0.5), 0});
  EXPECT_EQ(stroke_under_pointer(strokes, view, mid.x - 2, mid.y - 2, 8), 0u);
  const Vec3d inside = view.to_display({0.5, 0.5, 0});
  EXPECT_EQ(stroke_under_pointer(strokes, view, inside.x, inside.y, 8), std::nullopt);
  // The same stroke behind the eye (z = 6 > 5) is not on the screen at all.
  DrawnStroke behind = stroke_of({{{-1, 0, 6}, {1, 0, 6}}});
  const std::vector<DrawnStroke> back{behind};
  for (double x = 0; x <= 400; x += 25)
    EXPECT_EQ(stroke_under_pointer(back, view, x, 150, 50), std::nullopt) << x;
  EXPECT_EQ(stroke_under_pointer(std::vector<DrawnStroke>{}, view, 200, 150, 8), std::nullopt);
}

}  // namespace
}  // namespace sketch
