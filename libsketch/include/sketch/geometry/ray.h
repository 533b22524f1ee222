// SPDX-License-Identifier: BSD-3-Clause
// A ray p(t) = origin + t * direction, valid for t in (t_min, t_max).
#pragma once

#include <limits>

#include "sketch/geometry/vec.h"

namespace sketch {

struct Ray {
  Vec3f origin;
  Vec3f direction;
  float t_min = 0.0f;
  float t_max = std::numeric_limits<float>::infinity();

  Vec3f at(float t) const { return origin + direction * t; }
};

/// Double-precision ray, as the camera produces it; converted to Ray for traversal.
struct RayD {
  Vec3d origin;
  Vec3d direction;

  Vec3d at(double t) const { return origin + direction * t; }
  Ray to_float() const { return Ray{Vec3f(origin), Vec3f(direction)}; }
};

}  // namespace sketch
