// SPDX-License-Identifier: BSD-3-Clause
// A stroke with everything derived from it: its projected points, its curve, and how it looks
// (width, colour, label). What a document stores for each stroke.
#pragma once

#include <memory>
#include <string>

#include "sketch/strokes/curve.h"
#include "sketch/strokes/projection.h"
#include "sketch/strokes/scene.h"
#include "sketch/strokes/stroke.h"

namespace sketch {

struct Color {
  double r = 0.9, g = 0.35, b = 0.1;  ///< 0..1
  bool operator==(const Color&) const = default;
};

/// JSON kept from a loaded document so that keys this version does not know survive a save.
/// Opaque outside the document code.
struct PreservedJson;

struct DrawnStroke {
  Stroke stroke;               ///< raw input: every sample, the camera, the settings
  ProjectedStroke projection;  ///< one point per sample (exact surface hits) and the pieces
  Curve3D curve;
  double width = 0;  ///< world units at full pressure (settings.width_px at the stroke's depth)
  Color color;
  std::string label;
  std::shared_ptr<const PreservedJson> preserved;

  /// Curve length in world units.
  double length() const { return curve.length(); }
};

/// Projects and fits a stroke.
DrawnStroke draw_stroke(const Scene& scene, Stroke stroke);

/// Fits again from the retained points (no scene needed), with the stroke's settings.
void refit(DrawnStroke& drawn);

/// Projects the raw samples again with the stroke's camera and settings, then fits.
void reproject(DrawnStroke& drawn, const Scene& scene);

/// Moves every point attached to a mesh to where its surface, triangle and barycentrics now
/// are (after Scene::set_transform), refreshes normals, then refits. Returns the number of
/// points that moved. Points whose attachment no longer names a triangle are kept in place.
std::size_t follow_surfaces(DrawnStroke& drawn, const Scene& scene);

}  // namespace sketch
