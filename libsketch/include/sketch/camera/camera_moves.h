// SPDX-License-Identifier: BSD-3-Clause
// Moving the view's camera the way sketch3d's users expect, as pure maths on the camera
// contract: orbit about the focal point, pan, dolly, frame a box, and the standard views. The
// app's VTK camera only takes the results (app/gui/camera_controller.cpp).
#pragma once

#include "sketch/camera/camera.h"
#include "sketch/geometry/bbox.h"
#include "sketch/geometry/vec.h"

namespace sketch {

/// Degrees the camera orbits per display pixel dragged.
inline constexpr double kOrbitDegreesPerPixel = 0.4;

/// `p` rotated by `degrees` (right-handed) about the line through `centre` along `axis`
/// (need not be unit length; must not be zero).
Vec3d rotate_about(const Vec3d& p, const Vec3d& centre, const Vec3d& axis, double degrees);

/// The trackball: a drag of (dx, dy) display pixels (y up) orbits the eye about the focal
/// point, first by -dx * kOrbitDegreesPerPixel about the view up, then by
/// -dy * kOrbitDegreesPerPixel about the camera's left (-u); the view up is turned with it and
/// made perpendicular to the new view direction. The eye keeps its distance from the focal point.
Camera orbit(Camera camera, double dx, double dy);

/// Moves eye and focal point together, in the view plane, so that what is at the focal depth
/// follows a drag of (dx, dy) display pixels (y up): one pixel is the pixel footprint at the
/// focal distance for the camera's viewport height.
Camera pan(Camera camera, double dx, double dy);

/// factor > 1 moves the eye closer to the focal point (its distance divided by factor); with a
/// parallel projection the parallel scale shrinks instead. A factor <= 0 changes nothing.
Camera dolly(Camera camera, double factor);

/// Frames `bounds` (not empty) looking from the camera's current direction: the focal point is
/// the box's centre and the sphere around the box just fits in the narrower of the view angles
/// (the vertical one, or the horizontal one of a viewport taller than wide). The view angle is
/// set back to 30 degrees and the parallel scale is the sphere's radius (divided by the aspect
/// when the viewport is taller than wide). A view up along the view direction is replaced by
/// one across it. A box of a single point counts as radius 0.5.
Camera frame_bounds(Camera camera, const WorldBounds& bounds);

/// The standard views; front looks down -z with +y up.
enum class StandardView { front, back, left, right, top, bottom };

/// The camera looking at the centre of `bounds` (the origin when empty) from the standard
/// direction `view`, unit distance away, with that view's up. frame_bounds() it to see the box.
Camera standard_view(Camera camera, StandardView view, const WorldBounds& bounds);

}  // namespace sketch
