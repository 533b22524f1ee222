// SPDX-License-Identifier: BSD-3-Clause
// Where a ray meets a drawing surface of a Scene.
#pragma once

#include <cstdint>

#include "sketch/geometry/vec.h"

namespace sketch {

/// The `surface` value of a point placed on a stroke's own view-parallel plane (placement
/// "first hit depth", or a miss carried at the last hit's depth): it belongs to no surface.
inline constexpr int kViewPlane = -1;

struct SurfaceHit {
  int surface = kViewPlane;    ///< index in the Scene (meshes and planes share one numbering)
  std::int64_t triangle = -1;  ///< mesh triangle in file order; -1 on a plane or view plane
  double b1 = 0;  ///< barycentrics on the triangle (mesh frame): (1-b1-b2) v0 + b1 v1 + b2 v2
  double b2 = 0;
  double t = 0;  ///< ray parameter in the world (point = origin + t direction)
  Vec3d point;   ///< exact point on the surface, world coordinates
  Vec3d normal;  ///< unit world normal, facing the ray's origin

  bool operator==(const SurfaceHit&) const = default;
};

}  // namespace sketch
