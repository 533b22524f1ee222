// SPDX-License-Identifier: BSD-3-Clause
#include "strokes_test_support.h"

#include <cmath>
#include <fstream>
#include <limits>
#include <numbers>
#include <random>
#include <sstream>

#include "sketch/strokes/curve_fitting.h"

namespace sketch::testing {

std::shared_ptr<TriangleMesh> grid_mesh(int n, float s) {
  auto m = std::make_shared<TriangleMesh>();
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i)
      m->positions.push_back({-s + 2 * s * i / n, -s + 2 * s * j / n, 0});
  auto id = [n](int i, int j) { return static_cast<std::uint32_t>(j * (n + 1) + i); };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const std::uint32_t q[4] = {id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)};
      m->add_polygon(q, 4);
    }
  return m;
}

std::shared_ptr<TriangleMesh> sphere_mesh(int rings, int segments, float r) {
  auto m = std::make_shared<TriangleMesh>();
  for (int j = 0; j <= rings; ++j) {
    const double th = std::numbers::pi * j / rings;
    for (int i = 0; i < segments; ++i) {
      const double ph = 2 * std::numbers::pi * i / segments;
      m->positions.push_back(Vec3f(Vec3d{r * std::sin(th) * std::cos(ph),
                                         r * std::sin(th) * std::sin(ph), r * std::cos(th)}));
    }
  }
  auto id = [segments](int i, int j) {
    return static_cast<std::uint32_t>(j * segments + (i % segments));
  };
  for (int j = 0; j < rings; ++j)
    for (int i = 0; i < segments; ++i) {
      const std::uint32_t q[4] = {id(i, j), id(i, j + 1), id(i + 1, j + 1), id(i + 1, j)};
      m->add_polygon(q, 4);
    }
  return m;
}

Camera looking_down(double distance, double view_angle) {
  Camera c;
  c.position = {0, 0, distance};
  c.focal_point = {0, 0, 0};
  c.view_up = {0, 1, 0};
  c.view_angle = view_angle;
  c.viewport_width = 400;
  c.viewport_height = 300;
  return c;
}

void contract_ray(const Camera& c, double x, double y, Vec3d& origin, Vec3d& direction) {
  const double nx = 2 * x / c.viewport_width - 1, ny = 2 * y / c.viewport_height - 1;
  const Vec3d f = c.focal_point - c.position;
  const Vec3d w = f / std::sqrt(dot(f, f));
  const Vec3d uu = cross(w, c.view_up);
  const Vec3d u = uu / std::sqrt(dot(uu, uu));
  const Vec3d v = cross(u, w);
  const double aspect = c.viewport_width / c.viewport_height;
  if (c.parallel_projection) {
    origin = c.position + u * (nx * c.parallel_scale * aspect) + v * (ny * c.parallel_scale);
    direction = w;
    return;
  }
  const double h = std::tan(c.view_angle * std::numbers::pi / 360);
  const Vec3d d = w + u * (nx * h * aspect) + v * (ny * h);
  origin = c.position;
  direction = d / std::sqrt(dot(d, d));
}

std::vector<PenSample> wavy_samples(const Camera& c, int n, double amplitude_px) {
  std::vector<PenSample> s;
  for (int i = 0; i < n; ++i) {
    const double f = static_cast<double>(i) / std::max(n - 1, 1);
    PenSample p;
    p.x = c.viewport_width * (0.15 + 0.7 * f);
    p.y = c.viewport_height * 0.5 + amplitude_px * std::sin(f * 3 * std::numbers::pi);
    p.pressure = 0.3 + 0.6 * std::sin(f * std::numbers::pi);
    p.time = 0.001 * i;
    s.push_back(p);
  }
  return s;
}

TempFolder::TempFolder() {
  std::random_device rd;
  path_ = std::filesystem::temp_directory_path() / ("sketch3d-strokes-" + std::to_string(rd()));
  std::filesystem::create_directories(path_);
}

TempFolder::~TempFolder() {
  std::error_code ec;
  std::filesystem::remove_all(path_, ec);
}

std::string TempFolder::write(const std::string& name, const std::string& text) const {
  std::ofstream(file(name), std::ios::binary) << text;
  return file(name).string();
}

std::string read_file_text(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

double distance_to_curve(const std::vector<FittedSegment>& segments, const Vec3d& q) {
  double best = std::numeric_limits<double>::infinity();
  for (const FittedSegment& s : segments) {
    const double t = s.curve.closest_parameter(q);
    best = std::min(best, length(s.curve.at(t) - q));
  }
  return best;
}

}  // namespace sketch::testing
