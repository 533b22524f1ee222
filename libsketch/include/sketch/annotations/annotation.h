// SPDX-License-Identifier: BSD-3-Clause
// Annotations: what a document holds besides its surfaces. Every kind (drawn curves, curves
// without samples, landmarks, lines, angles) carries the same identity and semantics: a stable
// id, a label, a category, a description and tags. docs/annotations.md describes the model.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "sketch/annotations/annotation_info.h"
#include "sketch/annotations/region.h"
#include "sketch/annotations/surface_path.h"
#include "sketch/strokes/drawn_stroke.h"
#include "sketch/strokes/surface_hit.h"

namespace sketch {

/// A class of annotations: a name (unique in the document), its colour and what it means, and
/// whether its annotations are shown and may be changed.
struct Category {
  std::string name;
  Color color;
  std::string description;
  bool visible = true;
  bool locked = false;  ///< its annotations cannot be erased, moved or edited in the app
  bool operator==(const Category&) const = default;
};

/// A curve with no pen samples (imported, computed along the surface or mirrored): only its
/// bound polyline.
struct SurfaceCurve {
  AnnotationInfo info;
  SurfacePath path;
  std::string origin;  ///< where it came from: "imported", "geodesic", "mirrored", ...
  Color color;
  std::optional<RegionSide> region;  ///< a closed curve on a mesh may define a region
  std::shared_ptr<const PreservedJson> preserved;
};

enum class MarkupKind {
  landmarks,  ///< named points (one, or a template's ordered list)
  line,       ///< two points: a distance
  angle,      ///< three points: the angle at the second
};

/// "landmarks", "line", "angle"; parse_markup_kind throws std::invalid_argument otherwise.
const char* markup_kind_name(MarkupKind kind);
MarkupKind parse_markup_kind(const std::string& name);

/// One named point of a markup. A template's landmark not placed yet, or skipped, has no
/// position (exported to Slicer as positionStatus "undefined").
struct ControlPoint {
  std::string name;
  std::optional<SurfaceHit> position;  ///< bound to a mesh or plane, or free (kViewPlane)
  bool skipped = false;                ///< the user skipped it in a template's walk
  bool operator==(const ControlPoint&) const = default;
};

struct Markup {
  AnnotationInfo info;
  MarkupKind kind = MarkupKind::landmarks;
  std::vector<ControlPoint> points;  ///< a line has 2, an angle 3
  Color color;
  std::shared_ptr<const PreservedJson> preserved;
};

}  // namespace sketch
