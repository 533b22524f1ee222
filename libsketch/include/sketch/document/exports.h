// SPDX-License-Identifier: BSD-3-Clause
// Exporting a document's annotations: VTK XML PolyData, Wavefront OBJ, CSV, 3D Slicer markups,
// MeshLab PickPoints and W3C Web Annotation (the last two: sketch/document/interop.h).
#pragma once

#include <ostream>
#include <string>

#include "sketch/document/document.h"

namespace sketch {

enum class ExportFormat { vtp, obj, csv, markups, pp, wadm };

/// "vtp", "obj", "csv", "mrk.json", "pp", "wadm.jsonld"; throws std::invalid_argument otherwise.
ExportFormat parse_export_format(const std::string& name);
/// From a file name's ending (.vtp, .obj, .csv, .mrk.json, .pp, .wadm.jsonld); throws
/// std::invalid_argument.
ExportFormat export_format_of(const std::string& path);

struct ExportOptions {
  int points_per_segment = 8;  ///< curve evaluation steps per Bézier segment
  /// The markups' declared coordinate system. Our world coordinates are the meshes' own; a mesh
  /// file in LPS (Slicer's file convention) makes them LPS.
  std::string markups_coordinate_system = "LPS";
  /// Web Annotation: the annotations' IRIs are this followed by "annotation-ID" (the collection
  /// "collection", its page "page-1"). Give an http(s) base where the annotations are published.
  std::string web_annotation_base = "urn:sketch3d:";
};

/// VTK XML PolyData (ASCII): one polyline per piece; point data width, pressure, arc_length,
/// surface, triangle_id, stroke; field data label (one string per stroke) and length.
void write_vtp(const Document& document, std::ostream& out, const ExportOptions& options = {});
/// OBJ: `v` lines and one `l` element per piece, grouped per stroke (`o stroke_N label`).
void write_obj(const Document& document, std::ostream& out, const ExportOptions& options = {});
/// CSV, one row per curve point:
/// stroke,piece,index,x,y,z,width,pressure,arc_length,surface,triangle,label
void write_csv(const Document& document, std::ostream& out, const ExportOptions& options = {});
/// 3D Slicer markups JSON (schema v1.0.3), one markup per annotation in id order: landmarks as
/// "Fiducial", lines "Line", angles "Angle", curves "Curve" (Slicer's open curve; its enum has
/// no "OpenCurve") or "ClosedCurve", one per piece of a drawn stroke, from the bound polyline
/// (the evaluated curve for a piece without one). Positions are our world coordinates declared
/// in markups_coordinate_system. Each markup carries a "sketch3d" extension (ids, category,
/// tags, unit, bindings, mesh hashes) that import_markups reads back (docs/interop.md).
void write_markups(const Document& document, std::ostream& out, const ExportOptions& options = {});

/// Writes `text` to `path` atomically (a temporary file in the same folder, then a rename).
/// Throws std::runtime_error naming the file and what failed.
void save_text_atomically(const std::string& path, const std::string& text);

/// Writes `path` in `format` (atomically). Throws std::runtime_error naming the file.
void export_document(const Document& document, const std::string& path, ExportFormat format,
                     const ExportOptions& options = {});

}  // namespace sketch
