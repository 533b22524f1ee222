// SPDX-License-Identifier: BSD-3-Clause
// PressureCurve as the app keeps it: its kinds, control points and settings text.
#include "sketch/tablet/pressure_curve.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

namespace sketch::tablet {
namespace {

TEST(PressureCurveText, RoundTripsEveryKindExactly) {
  const PressureCurve curves[] = {
      PressureCurve(),
      PressureCurve::gamma(0.7),
      PressureCurve::gamma(1.0 / 3),
      PressureCurve::bezier(0.25, 0.6, 0.5, 0.95),
      PressureCurve::bezier(1.0 / 3, 0.1 + 0.2, 0, 1),
  };
  for (const PressureCurve& c : curves) {
    const PressureCurve back = PressureCurve::from_string(c.to_string());
    EXPECT_EQ(back, c) << c.to_string();
    EXPECT_EQ(back.to_string(), c.to_string());
    for (int i = 0; i <= 20; ++i)
      EXPECT_EQ(back(i / 20.0), c(i / 20.0)) << c.to_string();  // bit for bit
  }
}

TEST(PressureCurveText, IsShortAndReadable) {
  EXPECT_EQ(PressureCurve().to_string(), "identity");
  EXPECT_EQ(PressureCurve::gamma(0.7).to_string(), "gamma 0.7");
  EXPECT_EQ(PressureCurve::bezier(0.25, 0.6, 0.5, 0.95).to_string(), "bezier 0.25 0.6 0.5 0.95");
  EXPECT_EQ(PressureCurve::bezier(0, 0, 1, 1).to_string(), "bezier 0 0 1 1");
  // Spaces and tabs between the fields, in any amount.
  EXPECT_EQ(PressureCurve::from_string("  bezier\t0.25  0.6 0.5\t\t0.95 "),
            PressureCurve::bezier(0.25, 0.6, 0.5, 0.95));
  EXPECT_EQ(PressureCurve::from_string("gamma 2"), PressureCurve::gamma(2));
  EXPECT_EQ(PressureCurve::from_string("identity"), PressureCurve());
}

TEST(PressureCurveText, RejectsWhatItCannotRead) {
  const char* const texts[] = {"",
                               "   ",
                               "linear",
                               "Bezier 0 0 1 1",
                               "identity 1",
                               "gamma",
                               "gamma 0",
                               "gamma -1",
                               "gamma nan",
                               "gamma inf",
                               "gamma 1x",
                               "gamma 0.5 0.5",
                               "bezier 0.2 0.5 0.6",
                               "bezier 0.2 0.5 0.6 0.9 1",
                               "bezier 1.5 0 0 1",
                               "bezier 0 0 -0.1 1",
                               "bezier 0 1.2 1 1",
                               "bezier 0 0 1 -0.5",
                               "bezier a b c d",
                               "bezier 0,2 0 1 1"};
  for (const std::string bad : texts) {
    try {
      PressureCurve::from_string(bad);
      ADD_FAILURE() << "accepted \"" << bad << "\"";
    } catch (const std::invalid_argument& e) {
      // The message quotes the text it could not read.
      EXPECT_NE(std::string(e.what()).find("pressure curve \"" + bad + "\""), std::string::npos)
          << e.what();
    }
  }
}

TEST(PressureCurveText, SaysWhatIsWrong) {
  auto message = [](const std::string& text) {
    try {
      PressureCurve::from_string(text);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_EQ(message("bezier 0.2 0.5 0.6"),
            "pressure curve \"bezier 0.2 0.5 0.6\": \"bezier\" takes 4 numbers");
  EXPECT_EQ(message("gamma x"), "pressure curve \"gamma x\": \"x\" is not a finite number");
  EXPECT_EQ(message("soft"),
            "pressure curve \"soft\": expected identity, gamma G or bezier X1 Y1 X2 Y2");
}

TEST(PressureCurve, KindsAndControlPoints) {
  EXPECT_EQ(PressureCurve().kind(), PressureCurve::Kind::identity);
  EXPECT_EQ(PressureCurve::gamma(2).kind(), PressureCurve::Kind::gamma);
  EXPECT_EQ(PressureCurve::gamma(2).exponent(), 2);
  EXPECT_EQ(PressureCurve().exponent(), 1);
  const PressureCurve b = PressureCurve::bezier(0.1, 0.7, 0.4, 1);
  EXPECT_EQ(b.kind(), PressureCurve::Kind::bezier);
  EXPECT_EQ(b.control_points(), (std::array<double, 4>{0.1, 0.7, 0.4, 1}));
  // The straight line's handles, for the curve editor; the Bézier through them is the identity.
  const auto line = PressureCurve().control_points();
  EXPECT_EQ(line, (std::array<double, 4>{1.0 / 3, 1.0 / 3, 2.0 / 3, 2.0 / 3}));
  const PressureCurve same = PressureCurve::bezier(line[0], line[1], line[2], line[3]);
  for (int i = 0; i <= 10; ++i)
    EXPECT_NEAR(same(i / 10.0), i / 10.0, 1e-12);
  EXPECT_NE(same, PressureCurve());  // equal values, different kinds
  EXPECT_NE(PressureCurve::gamma(2), PressureCurve::gamma(2.5));
  EXPECT_EQ(PressureCurve::bezier(0.1, -1, 0.4, 3), PressureCurve::bezier(0.1, 0, 0.4, 1));
}

TEST(PressureCurve, BezierValuesAreThoseOfItsControlPoints) {
  // x(t) = 3(1-t)^2 t x1 + 3(1-t) t^2 x2 + t^3, y(t) likewise: at t = 1/2, x = (3 x1 + 3 x2 +
  // 1) / 8 and y = (3 y1 + 3 y2 + 1) / 8.
  const PressureCurve c = PressureCurve::bezier(0.25, 0.6, 0.5, 0.95);
  EXPECT_NEAR(c((3 * 0.25 + 3 * 0.5 + 1) / 8), (3 * 0.6 + 3 * 0.95 + 1) / 8, 1e-12);
  EXPECT_NEAR(c(0), 0, 1e-12);
  EXPECT_NEAR(c(1), 1, 1e-12);
  EXPECT_EQ(c(-0.5), c(0));
  EXPECT_EQ(c(7), c(1));
}

}  // namespace
}  // namespace sketch::tablet
