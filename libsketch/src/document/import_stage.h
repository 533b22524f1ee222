// SPDX-License-Identifier: BSD-3-Clause
// Private to libsketch: the second half of every import (Slicer markups, PickPoints). The
// readers turn a file into FileAnnotations (positions in our world coordinates); apply_import
// binds their points to the scene (bindings read back, or Scene::snap), walks curves, gives
// ids, adds categories, and appends everything to the document, or nothing when it fails.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "sketch/document/document.h"
#include "sketch/document/interop.h"

namespace sketch::interop {

/// A control point as the file gives it.
struct FilePoint {
  std::string name;
  std::optional<Vec3d> position;  ///< world coordinates; nullopt: undefined (skipped)
  /// Our own export: the recorded binding (its point is `position`). Kept when its mesh's
  /// hash matches and it still lies at `position`; otherwise the point is snapped.
  std::optional<SurfaceHit> binding;
  std::size_t index = 0;  ///< in the file's markup
  bool skipped = false;   ///< a template landmark skipped (our own export says so)
};

struct FileAnnotation {
  bool curve = false;  ///< a SurfaceCurve; else a Markup of `kind`
  MarkupKind kind = MarkupKind::landmarks;
  bool closed = false;
  AnnotationInfo info;  ///< info.id: the file's id (0 when it has none)
  std::string origin = "imported";
  Color color;
  std::optional<RegionSide> region;
  std::vector<FilePoint> points;
  std::map<int, std::string> mesh_hashes;  ///< surface -> hash of the mesh it was bound to
  /// Read back from our own export: a curve's points are its whole polyline (not walked).
  bool own = false;
};

struct FileContents {
  std::vector<FileAnnotation> annotations;
  std::vector<Category> categories;  ///< from our extension: added when missing
  std::vector<std::string> notes;
};

/// Appends the file's annotations to `document` (strong guarantee). `file` names the file in
/// the report.
ImportReport apply_import(Document& document, const Scene& scene, const ImportOptions& options,
                          const std::string& file, FileContents contents);

/// Reads a whole file as text; throws ParseError naming it when it cannot be read or is larger
/// than kMaxDocumentBytes.
std::string read_import_file(const std::string& path);

/// A number as the report prints it ("%.6g").
std::string number(double v);

}  // namespace sketch::interop
