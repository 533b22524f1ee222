// SPDX-License-Identifier: BSD-3-Clause
// Small meshes built in code for the unit tests.
#pragma once

#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>

#include "sketch/mesh/mesh.h"

namespace sketch::testing {

/// A closed UV sphere: `rings` x `segments` quads split into triangles, plus pole fans.
inline TriangleMesh uv_sphere(int rings, int segments, float radius = 1.0f,
                              Vec3f center = {0, 0, 0}) {
  TriangleMesh m;
  m.positions.push_back(center + Vec3f{0, 0, radius});
  for (int r = 1; r < rings; ++r) {
    const double theta = std::numbers::pi * r / rings;
    for (int s = 0; s < segments; ++s) {
      const double phi = 2 * std::numbers::pi * s / segments;
      m.positions.push_back(center + Vec3f(Vec3d{std::sin(theta) * std::cos(phi),
                                                 std::sin(theta) * std::sin(phi), std::cos(theta)} *
                                           static_cast<double>(radius)));
    }
  }
  m.positions.push_back(center + Vec3f{0, 0, -radius});
  const auto ring = [&](int r, int s) {
    return static_cast<std::uint32_t>(1 + (r - 1) * segments + (s % segments));
  };
  const auto south = static_cast<std::uint32_t>(m.positions.size() - 1);
  for (int s = 0; s < segments; ++s)
    m.triangles.push_back({0, ring(1, s), ring(1, s + 1)});
  for (int r = 1; r + 1 < rings; ++r)
    for (int s = 0; s < segments; ++s) {
      m.triangles.push_back({ring(r, s), ring(r + 1, s), ring(r + 1, s + 1)});
      m.triangles.push_back({ring(r, s), ring(r + 1, s + 1), ring(r, s + 1)});
    }
  for (int s = 0; s < segments; ++s)
    m.triangles.push_back({ring(rings - 1, s), south, ring(rings - 1, s + 1)});
  return m;
}

/// Random triangles of modest size in the unit cube.
inline TriangleMesh triangle_soup(std::size_t count, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> pos(0.0f, 1.0f);
  std::uniform_real_distribution<float> off(-0.05f, 0.05f);
  TriangleMesh m;
  for (std::size_t i = 0; i < count; ++i) {
    const Vec3f c{pos(rng), pos(rng), pos(rng)};
    const auto base = static_cast<std::uint32_t>(m.positions.size());
    for (int k = 0; k < 3; ++k)
      m.positions.push_back(c + Vec3f{off(rng), off(rng), off(rng)});
    m.triangles.push_back({base, base + 1, base + 2});
  }
  return m;
}

/// A flat grid of (n x n) quads in z = 0 over [0,1]^2, each split into two triangles.
inline TriangleMesh grid(int n) {
  TriangleMesh m;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i)
      m.positions.push_back({static_cast<float>(i) / n, static_cast<float>(j) / n, 0.0f});
  const auto id = [&](int i, int j) { return static_cast<std::uint32_t>(j * (n + 1) + i); };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      m.triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      m.triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  return m;
}

}  // namespace sketch::testing
