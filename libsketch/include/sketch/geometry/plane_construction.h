// SPDX-License-Identifier: BSD-3-Clause
// Making drawing planes: the plane a new document starts with, a plane turned to a normal, moved
// through a point, facing the view, or standing along a surface normal. (Fitting a plane to
// points is fit_plane in plane.h; to a stroke, fit_plane_to_stroke in strokes/stroke_plane.h.)
#pragma once

#include "sketch/geometry/bbox.h"
#include "sketch/geometry/plane.h"
#include "sketch/geometry/vec.h"

namespace sketch {

/// Where a new plane goes: the centre of `bounds`, or the origin when they are empty.
Vec3d new_plane_point(const WorldBounds& bounds);

/// The plane a new document starts with: through new_plane_point(bounds), normal +z, unbounded.
DrawingPlane default_plane(const WorldBounds& bounds);

/// `plane` turned so its normal is `normal` (which must not be zero), through the same point;
/// its u axis and rectangle are kept.
DrawingPlane with_normal(DrawingPlane plane, const Vec3d& normal);

/// `plane` moved, keeping its orientation and rectangle, so it passes through `point`.
DrawingPlane through_point(DrawingPlane plane, const Vec3d& point);

/// The unbounded plane through `point` that faces the viewer: its unit normal points back along
/// `view_direction` (the direction the camera looks, need not be unit length).
DrawingPlane facing_view(const Vec3d& point, const Vec3d& view_direction);

/// The plane through `point` that contains `surface_normal` (its u axis) and faces the view as
/// well as it can: its unit normal is `view_direction` with its part along the surface normal
/// removed, or `view_right` (the camera's right vector) when the view looks along the surface
/// normal. Unbounded.
DrawingPlane along_surface_normal(const Vec3d& point, const Vec3d& surface_normal,
                                  const Vec3d& view_direction, const Vec3d& view_right);

/// The box the plane's 3D handle is placed in: the scene's `bounds`, or, when they are empty, a
/// cube of half side 1 around the plane's point.
WorldBounds plane_handle_bounds(const DrawingPlane& plane, const WorldBounds& bounds);

}  // namespace sketch
