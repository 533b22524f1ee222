// SPDX-License-Identifier: BSD-3-Clause
// Private to libsketch: the JSON of a document's parts (strokes, annotations, categories), used
// by the document reader and writer (document_json.cpp).
#pragma once

#include <string>

#include "json_reading.h"
#include "sketch/document/document.h"

namespace sketch::document_parts {

using json_reading::Json;

/// What bound points of a document may name: surfaces 0..surfaces-1, the first `meshes` of
/// them meshes (with triangles), and kViewPlane.
struct SurfaceCount {
  int meshes = 0;
  int surfaces = 0;
};

// ---- strokes (stroke_json.cpp) -------------------------------------------------------------

/// A stroke as version 1 writes it (version 2 adds the annotation keys: stroke_annotation_value).
Json stroke_value(const DrawnStroke& stroke);
DrawnStroke stroke_from(const Json& j, const std::string& place, SurfaceCount count);
/// A curve's Bézier segments under `type`: "bezier" for a stroke's fitted curve, "surface_path"
/// for the smooth form of a curve whose truth is its bound path. bezier_from fails on another
/// type.
Json bezier_value(const Curve3D& curve, const char* type);
Curve3D bezier_from(const Json& j, const std::string& place, const char* type);

// ---- annotations (annotation_json.cpp) -----------------------------------------------------

Json color_value(const Color& c);
Color color_from(const Json& j, const std::string& place);

/// Point, attachment [surface, triangle, b1, b2] and normal of a bound point (t is 0).
SurfaceHit bound_point_from(const Json& point, const Json& attachment, const Json* normal,
                            const std::string& point_place, const std::string& attachment_place,
                            const std::string& normal_place, SurfaceCount count);

/// A version-2 annotation object: the stroke's keys, then id, kind "stroke", the info, closed,
/// region and the bound paths.
Json stroke_annotation_value(const DrawnStroke& stroke);
Json curve_value(const SurfaceCurve& curve);
Json markup_value(const Markup& markup);
Json category_value(const Category& category);

/// Reads one element of "annotations" into the document's strokes, curves or markups.
void read_annotation(const Json& j, const std::string& place, SurfaceCount count, Document& doc);
Category category_from(const Json& j, const std::string& place);

}  // namespace sketch::document_parts
