// SPDX-License-Identifier: GPL-3.0-or-later
#include "synthetic_meshes.h"

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

namespace sketch::validation {

TriangleMesh jittered_sphere(int rings, int segments, double jitter, const Vec3d& center,
                             double radius, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double step = std::numbers::pi / rings;
  auto point = [&](double theta, double phi, bool pole) {
    const double th = pole ? theta : theta + u(rng) * jitter * step;
    const double ph = phi + u(rng) * jitter * step;
    const double r = radius * (1.0 + u(rng) * jitter * step);
    const Vec3d p =
        center + Vec3d{std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph), std::cos(th)} * r;
    return Vec3f(p);
  };
  TriangleMesh mesh;
  mesh.positions.push_back(point(0, 0, true));  // north pole: vertex 0
  for (int i = 1; i < rings; ++i)
    for (int j = 0; j < segments; ++j)
      mesh.positions.push_back(point(i * step, j * 2 * std::numbers::pi / segments, false));
  mesh.positions.push_back(point(std::numbers::pi, 0, true));  // south pole: last
  const auto ring = [&](int i, int j) {
    return static_cast<std::uint32_t>(1 + (i - 1) * segments +
                                      ((j % segments) + segments) % segments);
  };
  const auto south = static_cast<std::uint32_t>(mesh.positions.size() - 1);
  for (int j = 0; j < segments; ++j)
    mesh.triangles.push_back({0, ring(1, j), ring(1, j + 1)});
  for (int i = 1; i + 1 < rings; ++i) {
    for (int j = 0; j < segments; ++j) {
      const std::uint32_t quad[4] = {ring(i, j), ring(i + 1, j), ring(i + 1, j + 1),
                                     ring(i, j + 1)};
      mesh.add_polygon(quad, 4);
    }
  }
  for (int j = 0; j < segments; ++j)
    mesh.triangles.push_back({south, ring(rings - 1, j + 1), ring(rings - 1, j)});
  return mesh;
}

TriangleMesh lattice_height_field(int n, const Vec3f& origin, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<int> height(-32, 32);
  const float cell = 1.0f / 64;
  const float dz = 1.0f / 1024;
  TriangleMesh mesh;
  const auto id = [n](int i, int j) { return static_cast<std::uint32_t>(i * (n + 1) + j); };
  for (int i = 0; i <= n; ++i) {
    for (int j = 0; j <= n; ++j) {
      // The left third is flat; the rest is a rough terrain of exact heights.
      const float z = (3 * i < n) ? 0.0f : height(rng) * dz;
      mesh.positions.push_back(origin + Vec3f{i * cell, j * cell, z});
    }
  }
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      if ((i + j) % 2 == 0) {
        mesh.triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
        mesh.triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
      } else {
        mesh.triangles.push_back({id(i, j), id(i + 1, j), id(i, j + 1)});
        mesh.triangles.push_back({id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)});
      }
    }
  }
  return mesh;
}

}  // namespace sketch::validation
