// SPDX-License-Identifier: GPL-3.0-or-later
// Aiming a ray exactly at a float point, as the validation's edge and vertex rays are aimed.
#pragma once

#include "ray_sets/ray_set.h"
#include "sampling.h"

namespace sketch::rays::detail {

/// Appends the ray to `target` (float, as the mesh stores it) from an origin on the sphere of
/// 1.5 times the bounding radius or, as often, off the surface within 75 degrees of `normal` or
/// of its opposite at a distance between 1% and 100% of the radius. The origin is nudged when
/// that makes target - origin exact, so that the ray meets the target exactly. Returns false,
/// appending nothing, when the ray would have no direction.
bool append_aimed_ray(Sampler& s, const Sphere& sphere, const Vec3f& target, const Vec3d& normal,
                      RaySet& set);

}  // namespace sketch::rays::detail
