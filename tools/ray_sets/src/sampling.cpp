// SPDX-License-Identifier: GPL-3.0-or-later
#include "sampling.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace sketch::rays::detail {

Vec3d Sampler::unit_vector() {
  const double z = uniform(-1, 1);
  const double phi = uniform(0, 2 * std::numbers::pi);
  const double r = std::sqrt(std::max(0.0, 1 - z * z));
  return {r * std::cos(phi), r * std::sin(phi), z};
}

Vec3d Sampler::in_cone(const Vec3d& n, double half_angle) {
  const Vec3d helper = std::abs(n.x) < 0.6 ? Vec3d{1, 0, 0} : Vec3d{0, 1, 0};
  const Vec3d e1 = normalize(cross(n, helper));
  const Vec3d e2 = cross(n, e1);
  const double z = uniform(std::cos(half_angle), 1.0);
  const double phi = uniform(0, 2 * std::numbers::pi);
  const double r = std::sqrt(std::max(0.0, 1 - z * z));
  return n * z + e1 * (r * std::cos(phi)) + e2 * (r * std::sin(phi));
}

Sphere bounding_sphere(const TriangleMesh& mesh) {
  const BBox b = mesh.bounds();
  const double r = 0.5 * length(Vec3d(b.diagonal()));
  return {Vec3d(b.center()), r > 0 ? r : 1.0};
}

Camera random_camera(const Sphere& sphere, Sampler& s) {
  Camera c;
  c.viewport_width = 1600;
  c.viewport_height = 1200;
  c.view_angle = 30;
  const Vec3d dir = s.unit_vector();
  const double dist = sphere.radius / std::sin(c.view_angle * std::numbers::pi / 360.0) * 1.05;
  c.position = sphere.center + dir * dist;
  c.focal_point = sphere.center;
  c.view_up = std::abs(dir.z) < 0.9 ? Vec3d{0, 0, 1} : Vec3d{0, 1, 0};
  return c;
}

Ray random_ray(const Sphere& sphere, const BBox& box, Sampler& s) {
  const Vec3d o = sphere.center + s.unit_vector() * (2.0 * sphere.radius);
  const Vec3d target{s.uniform(box.lower.x, box.upper.x), s.uniform(box.lower.y, box.upper.y),
                     s.uniform(box.lower.z, box.upper.z)};
  return RayD{o, normalize(target - o)}.to_float();
}

Vec3d triangle_normal(const TriangleMesh& mesh, std::uint32_t k) {
  const auto& t = mesh.triangles[k];
  const Vec3d a(mesh.positions[t[0]]), b(mesh.positions[t[1]]), c(mesh.positions[t[2]]);
  const Vec3d n = cross(b - a, c - a);
  const double len = length(n);
  return len > 0 ? n / len : Vec3d{0, 0, 1};
}

}  // namespace sketch::rays::detail
