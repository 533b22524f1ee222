// SPDX-License-Identifier: GPL-3.0-or-later
#include "ray_sets/ray_set.h"

#include <array>
#include <cstdio>

namespace sketch::rays {

namespace {

/// In the order of RayKind.
constexpr std::array<const char*, 5> kKindNames = {"stroke", "mixed", "random", "edge", "vertex"};

}  // namespace

const char* ray_kind_name(RayKind kind) {
  const auto i = static_cast<std::size_t>(kind);
  return i < kKindNames.size() ? kKindNames[i] : "?";
}

std::optional<RayKind> parse_ray_kind(std::string_view name) {
  for (std::size_t i = 0; i < kKindNames.size(); ++i)
    if (name == kKindNames[i]) return static_cast<RayKind>(i);
  return std::nullopt;
}

RaySet make_ray_set(RayKind kind, const TriangleMesh& mesh, std::size_t count, std::uint64_t seed) {
  switch (kind) {
    case RayKind::stroke:
      return stroke_rays(mesh, count, seed);
    case RayKind::mixed:
      return mixed_rays(mesh, count, seed);
    case RayKind::random:
      return random_rays(mesh, count, seed);
    case RayKind::edge:
      return facing_edge_rays(mesh, count, seed);
    case RayKind::vertex:
      return vertex_rays(mesh, count, seed);
  }
  return RaySet{};
}

std::string hex(const Ray& ray) {
  char buf[256];
  std::snprintf(buf, sizeof buf, "Ray{{%af, %af, %af}, {%af, %af, %af}}", ray.origin.x,
                ray.origin.y, ray.origin.z, ray.direction.x, ray.direction.y, ray.direction.z);
  return buf;
}

}  // namespace sketch::rays
