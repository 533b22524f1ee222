// SPDX-License-Identifier: BSD-3-Clause
// Schneider's fitting algorithm, written from its description in Graphics Gems (1990):
// chord-length parameters; least-squares placement of the two inner control points along
// fixed end tangents; Newton-Raphson reparameterisation while the error is close; otherwise a
// split at the worst point with a shared tangent there, and recursion on both halves.
#include "sketch/strokes/curve_fitting.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace sketch {
namespace {

using Points = std::vector<PolylinePoint>;

Vec3d unit_or(const Vec3d& v, const Vec3d& fallback) {
  const double l = length(v);
  return l > 0 && std::isfinite(l) ? v / l : fallback;
}

// Direction leaving points[first] into the run (towards `last`), from the nearest point that
// differs.
Vec3d tangent_from(const Points& pts, std::size_t from, std::size_t towards) {
  const Vec3d chord = pts[towards].position - pts[from].position;
  const Vec3d fallback = unit_or(chord, Vec3d{1, 0, 0});
  const int step = towards > from ? 1 : -1;
  for (std::size_t i = from + step; i != towards + step; i += step) {
    const Vec3d d = pts[i].position - pts[from].position;
    if (length(d) > 0) return unit_or(d, fallback);
  }
  return fallback;
}

std::vector<double> chord_length_parameters(const Points& pts, std::size_t first,
                                            std::size_t last) {
  std::vector<double> u(last - first + 1, 0.0);
  for (std::size_t i = first + 1; i <= last; ++i)
    u[i - first] = u[i - first - 1] + length(pts[i].position - pts[i - 1].position);
  const double total = u.back();
  for (double& v : u)
    v = total > 0 ? v / total : 0.0;
  if (total > 0) u.back() = 1.0;
  return u;
}

CubicBezier generate(const Points& pts, std::size_t first, std::size_t last,
                     const std::vector<double>& u, const Vec3d& t1, const Vec3d& t2) {
  const Vec3d p0 = pts[first].position, p3 = pts[last].position;
  double c00 = 0, c01 = 0, c11 = 0, x0 = 0, x1 = 0;
  for (std::size_t i = 0; i < u.size(); ++i) {
    const auto b = bernstein3(u[i]);
    const Vec3d a1 = t1 * b[1], a2 = t2 * b[2];
    c00 += dot(a1, a1);
    c01 += dot(a1, a2);
    c11 += dot(a2, a2);
    const Vec3d rest = pts[first + i].position - (p0 * (b[0] + b[1]) + p3 * (b[2] + b[3]));
    x0 += dot(a1, rest);
    x1 += dot(a2, rest);
  }
  const double det = c00 * c11 - c01 * c01;
  double alpha1 = 0, alpha2 = 0;
  if (std::abs(det) > 1e-12 * std::max(c00 * c11, 1e-300)) {
    alpha1 = (x0 * c11 - x1 * c01) / det;
    alpha2 = (c00 * x1 - c01 * x0) / det;
  }
  const double chord = length(p3 - p0);
  const double eps = 1e-6 * chord;
  // Negative or tiny handles make loops or cusps: fall back to Wu/Barsky's heuristic.
  if (!(alpha1 > eps) || !(alpha2 > eps) || !std::isfinite(alpha1) || !std::isfinite(alpha2))
    alpha1 = alpha2 = chord / 3.0;
  return {{p0, p0 + t1 * alpha1, p3 + t2 * alpha2, p3}};
}

// Largest squared distance |B(u_i) - P_i|^2 and where it is (an inner index when possible).
double max_error(const Points& pts, std::size_t first, std::size_t last, const CubicBezier& c,
                 const std::vector<double>& u, std::size_t& worst) {
  double max_d = 0;
  worst = (first + last) / 2;
  for (std::size_t i = first; i <= last; ++i) {
    const Vec3d d = c.at(u[i - first]) - pts[i].position;
    const double d2 = dot(d, d);
    if (d2 > max_d) {
      max_d = d2;
      worst = i;
    }
  }
  if (last - first >= 2) worst = std::clamp(worst, first + 1, last - 1);
  return max_d;
}

std::vector<double> reparameterize(const Points& pts, std::size_t first, const CubicBezier& c,
                                   const std::vector<double>& u) {
  std::vector<double> out(u.size());
  for (std::size_t i = 0; i < u.size(); ++i) {
    const double t = u[i];
    const Vec3d d = c.at(t) - pts[first + i].position;
    const Vec3d d1 = c.derivative(t), d2 = c.second_derivative(t);
    const double num = dot(d, d1), den = dot(d1, d1) + dot(d, d2);
    double next = t;
    if (den > 0 && std::isfinite(num / den)) next = std::clamp(t - num / den, 0.0, 1.0);
    out[i] = next;
  }
  return out;
}

// Pressure along the segment: a scalar cubic with the end pressures kept, inner coefficients
// by least squares on the same parameters.
std::array<double, 4> fit_pressure(const Points& pts, std::size_t first, std::size_t last,
                                   const std::vector<double>& u) {
  const double p0 = pts[first].pressure, p3 = pts[last].pressure;
  double c00 = 0, c01 = 0, c11 = 0, x0 = 0, x1 = 0;
  for (std::size_t i = 0; i < u.size(); ++i) {
    const auto b = bernstein3(u[i]);
    c00 += b[1] * b[1];
    c01 += b[1] * b[2];
    c11 += b[2] * b[2];
    const double rest = pts[first + i].pressure - (p0 * b[0] + p3 * b[3]);
    x0 += b[1] * rest;
    x1 += b[2] * rest;
  }
  const double det = c00 * c11 - c01 * c01;
  double a = p0 + (p3 - p0) / 3.0, b = p0 + 2.0 * (p3 - p0) / 3.0;
  if (u.size() >= 4 && det > 1e-12) {
    a = (x0 * c11 - x1 * c01) / det;
    b = (c00 * x1 - c01 * x0) / det;
  }
  return {p0, a, b, p3};
}

class Fitter {
 public:
  Fitter(const Points& pts, const FitOptions& o) : pts_(pts), o_(o) {}

  void fit(std::size_t first, std::size_t last, const Vec3d& t1, const Vec3d& t2,
           std::vector<FittedSegment>& out) const {
    const double tol2 = o_.tolerance * o_.tolerance;
    if (last - first == 1) {
      const double d = length(pts_[last].position - pts_[first].position) / 3.0;
      const Vec3d p0 = pts_[first].position, p3 = pts_[last].position;
      const std::vector<double> u{0.0, 1.0};
      out.push_back({{{p0, p0 + t1 * d, p3 + t2 * d, p3}}, fit_pressure(pts_, first, last, u)});
      return;
    }
    std::vector<double> u = chord_length_parameters(pts_, first, last);
    CubicBezier c = generate(pts_, first, last, u, t1, t2);
    std::size_t worst;
    double err = max_error(pts_, first, last, c, u, worst);
    if (err <= tol2) return accept(c, first, last, u, out);
    if (err <= tol2 * o_.reparameterize_factor * o_.reparameterize_factor) {
      for (int it = 0; it < o_.newton_iterations; ++it) {
        std::vector<double> u2 = reparameterize(pts_, first, c, u);
        CubicBezier c2 = generate(pts_, first, last, u2, t1, t2);
        std::size_t worst2;
        const double err2 = max_error(pts_, first, last, c2, u2, worst2);
        if (err2 <= tol2) return accept(c2, first, last, u2, out);
        if (err2 >= err) break;  // not converging: split instead
        u = std::move(u2);
        c = c2;
        err = err2;
        worst = worst2;
      }
    }
    // Split at the worst point; the tangent there is shared by both halves.
    const Vec3d centre = unit_or(pts_[worst - 1].position - pts_[worst + 1].position,
                                 unit_or(pts_[first].position - pts_[last].position, -t1));
    fit(first, worst, t1, centre, out);
    fit(worst, last, -centre, t2, out);
  }

 private:
  void accept(const CubicBezier& c, std::size_t first, std::size_t last,
              const std::vector<double>& u, std::vector<FittedSegment>& out) const {
    out.push_back({c, fit_pressure(pts_, first, last, u)});
  }
  const Points& pts_;
  const FitOptions& o_;
};

}  // namespace

std::vector<FittedSegment> fit_cubic_beziers(const Points& points, const FitOptions& options) {
  std::vector<FittedSegment> out;
  if (points.empty()) return out;
  if (points.size() == 1) {
    const Vec3d p = points[0].position;
    const double w = points[0].pressure;
    out.push_back({{{p, p, p, p}}, {w, w, w, w}});
    return out;
  }
  // Runs between corners are fitted separately, each with its own end tangents.
  std::vector<std::size_t> breaks{0};
  std::vector<std::size_t> corners = options.corners;
  std::sort(corners.begin(), corners.end());
  for (std::size_t c : corners)
    if (c > breaks.back() && c + 1 < points.size()) breaks.push_back(c);
  breaks.push_back(points.size() - 1);
  const Fitter fitter(points, options);
  for (std::size_t k = 0; k + 1 < breaks.size(); ++k) {
    const std::size_t first = breaks[k], last = breaks[k + 1];
    fitter.fit(first, last, tangent_from(points, first, last), tangent_from(points, last, first),
               out);
  }
  return out;
}

}  // namespace sketch
