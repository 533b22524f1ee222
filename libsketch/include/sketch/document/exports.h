// SPDX-License-Identifier: BSD-3-Clause
// Exporting a document's curves: VTK XML PolyData, Wavefront OBJ, CSV and 3D Slicer markups.
#pragma once

#include <ostream>
#include <string>

#include "sketch/document/document.h"

namespace sketch {

enum class ExportFormat { vtp, obj, csv, markups };

/// "vtp", "obj", "csv", "mrk.json"; throws std::invalid_argument otherwise.
ExportFormat parse_export_format(const std::string& name);
/// From a file name's ending (.vtp, .obj, .csv, .mrk.json); throws std::invalid_argument.
ExportFormat export_format_of(const std::string& path);

struct ExportOptions {
  int points_per_segment = 8;  ///< curve evaluation steps per Bézier segment
  /// The markups' declared coordinate system. Our world coordinates are the meshes' own; a mesh
  /// file in LPS (Slicer's file convention) makes them LPS.
  std::string markups_coordinate_system = "LPS";
};

/// VTK XML PolyData (ASCII): one polyline per piece; point data width, pressure, arc_length,
/// surface, triangle_id, stroke; field data label (one string per stroke) and length.
void write_vtp(const Document& document, std::ostream& out, const ExportOptions& options = {});
/// OBJ: `v` lines and one `l` element per piece, grouped per stroke (`o stroke_N label`).
void write_obj(const Document& document, std::ostream& out, const ExportOptions& options = {});
/// CSV, one row per curve point:
/// stroke,piece,index,x,y,z,width,pressure,arc_length,surface,triangle,label
void write_csv(const Document& document, std::ostream& out, const ExportOptions& options = {});
/// 3D Slicer markups JSON (schema v1.0.3): one open curve per piece. Slicer's schema names
/// the open curve type "Curve" (its enum has no "OpenCurve"), so that is what is written.
void write_markups(const Document& document, std::ostream& out, const ExportOptions& options = {});

/// Writes `path` in `format` (atomically). Throws std::runtime_error naming the file.
void export_document(const Document& document, const std::string& path, ExportFormat format,
                     const ExportOptions& options = {});

}  // namespace sketch
