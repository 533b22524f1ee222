// SPDX-License-Identifier: BSD-3-Clause
// A stroke with everything derived from it: its projected points, its curve, and how it looks
// (width, colour, label). What a document stores for each stroke.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "sketch/annotations/annotation_info.h"
#include "sketch/annotations/region.h"
#include "sketch/annotations/surface_path.h"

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
  AnnotationInfo info;  ///< id, label, category, description, tags
  /// The stroke's bound polylines, one per piece (SurfacePath): its truth on the surface, used
  /// for lengths, regions and exports. A piece whose walk failed (it crossed a hole between two
  /// samples) has an empty path.
  std::vector<SurfacePath> paths;
  /// Closed: one piece whose last point joins its first (its ends met within
  /// settings.close_px, or the Close command). paths[0].closed is then true too.
  bool closed = false;
  /// A closed stroke on a mesh may define a region (the side of a seed, or the smaller side).
  std::optional<RegionSide> region;
  /// Its curve was edited (knots moved: sketch/editing/knot_editing.h): the curve and the
  /// paths made from it are the truth now, and refit() and reproject() keep them (the raw
  /// samples stay, for the record).
  bool edited = false;
  std::shared_ptr<const PreservedJson> preserved;

  /// Curve length in world units (the smooth curve; surface_length() is the polyline's).
  double length() const { return curve.length(); }
  /// Length of the bound polylines (pieces with an empty path count their hits, straight).
  double surface_length() const;
};

/// Projects and fits a stroke and traces its paths. A one-piece stroke of at least three points
/// whose first and last samples are within settings.close_px pixels, drawn along more than four
/// times that, closes: its path is closed (close_path) and a straight segment from the curve's
/// end back to its start ends the curve. When the closing walk fails, the stroke stays open.
DrawnStroke draw_stroke(const Scene& scene, Stroke stroke);

/// The Close command: closes an open stroke of one piece, its path walked from its end back to
/// its start and a straight closing segment on its curve. Throws std::invalid_argument when the
/// stroke is closed already or is not one piece, and PathError when its ends cannot be joined on
/// the surface (a hole between them); the stroke is then unchanged.
void close_stroke(DrawnStroke& drawn, const Scene& scene);

/// Traces the stroke's bound polylines again from its points (one per piece; a piece whose
/// walk fails gets an empty path) and walks a closed stroke's closing join. draw_stroke,
/// reproject and follow_surfaces do this; measuring a version-1 stroke, which stores none,
/// does it on a copy.
void trace_surface_paths(DrawnStroke& drawn, const Scene& scene);

/// Fits again from the retained points (no scene needed), with the stroke's settings; a closed
/// stroke gets its closing segment again. The paths are kept. An edited stroke is left as it is.
void refit(DrawnStroke& drawn);

/// Projects the raw samples again with the stroke's camera and settings, traces the paths again,
/// then fits (an edited stroke only gets its samples' points again: its curve and paths stay). A
/// closed stroke closes its path again (an empty closed path when that walk fails); one that is no
/// longer one piece opens and loses its region.
void reproject(DrawnStroke& drawn, const Scene& scene);

/// Moves every point attached to a mesh to where its surface, triangle and barycentrics now
/// are (after Scene::set_transform), refreshes normals, then refits. The paths' points follow
/// their triangles the same way (paths missing for some piece are traced again). Returns the
/// number of sample points that moved. Points whose attachment no longer names a triangle are
/// kept in place.
std::size_t follow_surfaces(DrawnStroke& drawn, const Scene& scene);

}  // namespace sketch
