// SPDX-License-Identifier: GPL-3.0-or-later
// What every ray generator draws from: one random stream (mt19937_64 with fixed-point uniforms,
// the same on every platform), the mesh's bounding sphere, and cameras looking at it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <random>

#include "sketch/camera/camera.h"
#include "sketch/geometry/ray.h"
#include "sketch/mesh/mesh.h"

namespace sketch::rays::detail {

class Sampler {
 public:
  explicit Sampler(std::uint64_t seed) : rng_(seed) {}
  std::uint64_t next() { return rng_(); }
  /// Uniform in [lo, hi): 53 random bits, no std distribution (their output differs between
  /// standard libraries).
  double uniform(double lo = 0, double hi = 1) {
    return lo + (hi - lo) * (double(rng_() >> 11) * 0x1.0p-53);
  }
  /// Uniform in [0, n), n > 0.
  std::size_t index(std::size_t n) { return static_cast<std::size_t>(rng_() % n); }
  bool coin() { return uniform() < 0.5; }
  /// Uniform on the unit sphere.
  Vec3d unit_vector();
  /// Uniform within `half_angle` radians of the unit vector n.
  Vec3d in_cone(const Vec3d& n, double half_angle);

 private:
  std::mt19937_64 rng_;
};

/// The mesh's bounding sphere: the centre of its box and half the box's diagonal.
struct Sphere {
  Vec3d center;
  double radius;
};
Sphere bounding_sphere(const TriangleMesh& mesh);

/// A camera on a random side of the mesh (1600x1200 px, 30 degrees) whose view just contains
/// the bounding sphere.
Camera random_camera(const Sphere& sphere, Sampler& s);

/// From the sphere of twice the bounding radius towards a uniform point of the box.
Ray random_ray(const Sphere& sphere, const BBox& box, Sampler& s);

/// Unit normal of triangle k ({0, 0, 1} when it has no area).
Vec3d triangle_normal(const TriangleMesh& mesh, std::uint32_t k);

}  // namespace sketch::rays::detail
