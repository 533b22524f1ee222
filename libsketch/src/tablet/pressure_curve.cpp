// SPDX-License-Identifier: BSD-3-Clause
#include "sketch/tablet/pressure_curve.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "sketch/io/number_text.h"

namespace sketch::tablet {

PressureCurve PressureCurve::gamma(double gamma) {
  if (!(gamma > 0) || !std::isfinite(gamma))
    throw std::invalid_argument("pressure gamma must be positive and finite");
  PressureCurve c;
  c.kind_ = Kind::gamma;
  c.gamma_ = gamma;
  return c;
}

PressureCurve PressureCurve::bezier(double x1, double y1, double x2, double y2) {
  auto in01 = [](double v) { return v >= 0 && v <= 1; };
  if (!in01(x1) || !in01(x2))
    throw std::invalid_argument("pressure curve control points need x in 0..1");
  if (!std::isfinite(y1) || !std::isfinite(y2))
    throw std::invalid_argument("pressure curve control points need finite y");
  PressureCurve c;
  c.kind_ = Kind::bezier;
  c.x1_ = x1;
  c.y1_ = std::clamp(y1, 0.0, 1.0);
  c.x2_ = x2;
  c.y2_ = std::clamp(y2, 0.0, 1.0);
  return c;
}

namespace {

double cubic(double t, double p1, double p2) {
  const double s = 1 - t;
  return 3 * s * s * t * p1 + 3 * s * t * t * p2 + t * t * t;
}

}  // namespace

double PressureCurve::operator()(double p) const {
  p = std::isnan(p) ? 0.0 : std::clamp(p, 0.0, 1.0);
  switch (kind_) {
    case Kind::identity:
      return p;
    case Kind::gamma:
      return std::clamp(std::pow(p, gamma_), 0.0, 1.0);
    case Kind::bezier: {
      // x(t) is non-decreasing for x1, x2 in 0..1: bisection finds t with x(t) = p.
      double lo = 0, hi = 1;
      for (int i = 0; i < 60; ++i) {
        const double mid = (lo + hi) / 2;
        (cubic(mid, x1_, x2_) < p ? lo : hi) = mid;
      }
      return std::clamp(cubic((lo + hi) / 2, y1_, y2_), 0.0, 1.0);
    }
  }
  return p;
}

std::array<double, 4> PressureCurve::control_points() const {
  if (kind_ == Kind::bezier) return {x1_, y1_, x2_, y2_};
  return {1.0 / 3, 1.0 / 3, 2.0 / 3, 2.0 / 3};
}

namespace {

std::string shortest(double v) {
  char buffer[32];
  const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, v);
  return ec == std::errc() ? std::string(buffer, end) : std::string("nan");
}

std::vector<std::string_view> fields_of(std::string_view text) {
  std::vector<std::string_view> fields;
  std::size_t i = 0;
  while (i < text.size()) {
    while (i < text.size() && (text[i] == ' ' || text[i] == '\t'))
      ++i;
    const std::size_t start = i;
    while (i < text.size() && text[i] != ' ' && text[i] != '\t')
      ++i;
    if (i > start) fields.push_back(text.substr(start, i - start));
  }
  return fields;
}

double number_of(std::string_view field, std::string_view text) {
  double v = 0;
  if (read_number(field, v) != NumberText::ok || !std::isfinite(v))
    throw std::invalid_argument("pressure curve \"" + std::string(text) + "\": \"" +
                                std::string(field) + "\" is not a finite number");
  return v;
}

}  // namespace

std::string PressureCurve::to_string() const {
  switch (kind_) {
    case Kind::identity:
      return "identity";
    case Kind::gamma:
      return "gamma " + shortest(gamma_);
    case Kind::bezier:
      return "bezier " + shortest(x1_) + " " + shortest(y1_) + " " + shortest(x2_) + " " +
             shortest(y2_);
  }
  return "identity";
}

PressureCurve PressureCurve::from_string(std::string_view text) {
  const std::vector<std::string_view> f = fields_of(text);
  const std::string quoted = "pressure curve \"" + std::string(text) + "\": ";
  auto expect_count = [&](std::size_t n) {
    if (f.size() != n)
      throw std::invalid_argument(quoted + "\"" + std::string(f[0]) + "\" takes " +
                                  std::to_string(n - 1) + " numbers");
  };
  if (f.empty()) throw std::invalid_argument(quoted + "empty");
  try {
    if (f[0] == "identity") {
      expect_count(1);
      return {};
    }
    if (f[0] == "gamma") {
      expect_count(2);
      return gamma(number_of(f[1], text));
    }
    if (f[0] == "bezier") {
      expect_count(5);
      const double x1 = number_of(f[1], text), y1 = number_of(f[2], text),
                   x2 = number_of(f[3], text), y2 = number_of(f[4], text);
      if (y1 < 0 || y1 > 1 || y2 < 0 || y2 > 1)
        throw std::invalid_argument("control points need y in 0..1");
      return bezier(x1, y1, x2, y2);
    }
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    throw std::invalid_argument(what.rfind("pressure curve \"", 0) == 0 ? what : quoted + what);
  }
  throw std::invalid_argument(quoted + "expected identity, gamma G or bezier X1 Y1 X2 Y2");
}

}  // namespace sketch::tablet
