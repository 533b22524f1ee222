// SPDX-License-Identifier: BSD-3-Clause
// Tablet area -> display mapping (letterbox, stretch, rotation, sub-area) and pressure curves.
#include "sketch/tablet/area_mapping.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace sketch::tablet {
namespace {

AreaMappingSettings settings(double w, double h, double aspect) {
  AreaMappingSettings s;
  s.target = {0, 0, w, h};
  s.tablet_aspect = aspect;
  return s;
}

struct P {
  double x, y;
};

P at(const AreaMapping& m, double u, double v) {
  P p{};
  m.map(u, v, p.x, p.y);
  return p;
}

#define EXPECT_AT(m, u, v, ex, ey) \
  do {                             \
    const P p_ = at(m, u, v);      \
    EXPECT_NEAR(p_.x, ex, 1e-9);   \
    EXPECT_NEAR(p_.y, ey, 1e-9);   \
  } while (0)

TEST(AreaMapping, StretchUsesTheWholeTargetWithYUp) {
  AreaMappingSettings s = settings(800, 600, 16.0 / 9);
  s.preserve_aspect = false;
  const AreaMapping m(s);
  EXPECT_AT(m, 0, 0, 0, 600);  // tablet top-left -> display top-left (y up)
  EXPECT_AT(m, 1, 1, 800, 0);
  EXPECT_AT(m, 0.25, 0.75, 200, 150);
}

TEST(AreaMapping, LetterboxKeepsTheAspect) {
  // A 2:1 tablet on a 800x600 viewport: 800x400, centred vertically (y 100..500).
  const AreaMapping wide(settings(800, 600, 2.0));
  EXPECT_NEAR(wide.active_rect().height, 400, 1e-9);
  EXPECT_AT(wide, 0, 0, 0, 500);
  EXPECT_AT(wide, 1, 1, 800, 100);
  EXPECT_AT(wide, 0.5, 0.5, 400, 300);
  // A 1:1 tablet on the same viewport: 600x600, centred horizontally (x 100..700).
  const AreaMapping square(settings(800, 600, 1.0));
  EXPECT_AT(square, 0, 0, 100, 600);
  EXPECT_AT(square, 1, 1, 700, 0);
}

TEST(AreaMapping, TargetOffset) {
  AreaMappingSettings s = settings(100, 50, 2.0);
  s.target.x = 10;
  s.target.y = 20;
  const AreaMapping m(s);
  EXPECT_AT(m, 0, 0, 10, 70);
  EXPECT_AT(m, 1, 1, 110, 20);
}

TEST(AreaMapping, Rotations) {
  // Square tablet, square target 100x100, stretch off: corners tell the rotation.
  for (const auto& [rot, tl_x, tl_y] :
       {std::tuple{Rotation::r0, 0.0, 100.0}, std::tuple{Rotation::r90, 100.0, 100.0},
        std::tuple{Rotation::r180, 100.0, 0.0}, std::tuple{Rotation::r270, 0.0, 0.0}}) {
    AreaMappingSettings s = settings(100, 100, 1.0);
    s.rotation = rot;
    const AreaMapping m(s);
    SCOPED_TRACE(int(rot));
    EXPECT_AT(m, 0, 0, tl_x, tl_y);  // where the tablet's top-left corner lands
  }
  // 180 (left-handed): u runs right to left, v bottom to top.
  AreaMappingSettings s = settings(100, 100, 1.0);
  s.rotation = Rotation::r180;
  EXPECT_AT(AreaMapping(s), 0.25, 0.1, 75, 10);
  // 90 on a 2:1 tablet: the user sees it 1:2, so it letterboxes to 50x100 in a 100x100 target.
  s = settings(100, 100, 2.0);
  s.rotation = Rotation::r90;
  const AreaMapping q(s);
  EXPECT_NEAR(q.active_rect().width, 50, 1e-9);
  EXPECT_NEAR(q.active_rect().x, 25, 1e-9);
  EXPECT_AT(q, 1, 0, 75, 0);  // top-right corner of the tablet -> bottom-right as seen
  EXPECT_THROW(rotation_from_degrees(45), std::invalid_argument);
  EXPECT_EQ(rotation_from_degrees(270), Rotation::r270);
}

TEST(AreaMapping, TiltFollowsTheRotationAndYUp) {
  double tx = 0, ty = 0;
  AreaMappingSettings s = settings(100, 100, 1.0);
  AreaMapping(s).map_tilt(30, 20, tx, ty);  // tablet: right and towards the user (down)
  EXPECT_DOUBLE_EQ(tx, 30);
  EXPECT_DOUBLE_EQ(ty, -20);  // display y is up
  s.rotation = Rotation::r180;
  AreaMapping(s).map_tilt(30, 20, tx, ty);
  EXPECT_DOUBLE_EQ(tx, -30);
  EXPECT_DOUBLE_EQ(ty, 20);
  s.rotation = Rotation::r90;  // tablet +u points down as seen, +v points left
  AreaMapping(s).map_tilt(30, 20, tx, ty);
  EXPECT_DOUBLE_EQ(tx, -20);
  EXPECT_DOUBLE_EQ(ty, -30);
}

TEST(AreaMapping, SubAreaAndClamping) {
  AreaMappingSettings s = settings(100, 100, 1.0);
  s.area = {0.5, 0.5, 1.0, 1.0};
  const AreaMapping m(s);
  EXPECT_AT(m, 0.5, 0.5, 0, 100);
  EXPECT_AT(m, 0.75, 1.0, 50, 0);
  EXPECT_AT(m, 0.1, 0.1, 0, 100);  // outside the area: clamped to its edge
  // Sub-area of a 2:1 tablet that is 0.5 wide and 1 high: physically square.
  s = settings(200, 100, 2.0);
  s.area = {0, 0, 0.5, 1};
  EXPECT_NEAR(AreaMapping(s).active_rect().width, 100, 1e-9);
  s.area = {0.5, 0, 0.5, 1};
  EXPECT_THROW(AreaMapping{s}, std::invalid_argument);
  s = settings(0, 100, 1.0);
  EXPECT_THROW(AreaMapping{s}, std::invalid_argument);
  s = settings(10, 100, 0.0);
  EXPECT_THROW(AreaMapping{s}, std::invalid_argument);
}

TEST(AreaMapping, ToPenSample) {
  const AreaMapping m(settings(200, 100, 2.0));
  TabletReport r;
  r.u = 0.5;
  r.v = 0.25;
  r.pressure = 0.25;
  r.tilt_x = 10;
  r.tilt_y = 5;
  r.time = 3.5;
  const PenSample s = to_pen_sample(r, m, PressureCurve::gamma(0.5), 1.0);
  EXPECT_DOUBLE_EQ(s.x, 100);
  EXPECT_DOUBLE_EQ(s.y, 75);
  EXPECT_DOUBLE_EQ(s.pressure, 0.5);
  EXPECT_DOUBLE_EQ(s.tilt_x, 10);
  EXPECT_DOUBLE_EQ(s.tilt_y, -5);
  EXPECT_DOUBLE_EQ(s.time, 2.5);
}

TEST(PressureCurve, IdentityGammaAndBezier) {
  const PressureCurve id;
  EXPECT_DOUBLE_EQ(id(0.3), 0.3);
  EXPECT_DOUBLE_EQ(id(-1), 0);
  EXPECT_DOUBLE_EQ(id(2), 1);
  const PressureCurve g = PressureCurve::gamma(2);
  EXPECT_DOUBLE_EQ(g(0.5), 0.25);
  EXPECT_DOUBLE_EQ(g(1), 1);
  // Control points on the diagonal: the Bézier is the identity.
  const PressureCurve lin = PressureCurve::bezier(1.0 / 3, 1.0 / 3, 2.0 / 3, 2.0 / 3);
  for (double p : {0.0, 0.1, 0.37, 0.5, 0.9, 1.0})
    EXPECT_NEAR(lin(p), p, 1e-9);
  // A soft curve lifts light pressure and stays monotonic.
  const PressureCurve soft = PressureCurve::bezier(0, 0.6, 0.4, 1);
  EXPECT_GT(soft(0.2), 0.35);
  double last = -1;
  for (int i = 0; i <= 100; ++i) {
    const double v = soft(i / 100.0);
    EXPECT_GE(v, last);
    last = v;
  }
  EXPECT_NEAR(soft(0), 0, 1e-9);
  EXPECT_NEAR(soft(1), 1, 1e-9);
  EXPECT_THROW(PressureCurve::gamma(0), std::invalid_argument);
  EXPECT_THROW(PressureCurve::bezier(1.5, 0, 0, 1), std::invalid_argument);
}

}  // namespace
}  // namespace sketch::tablet
