// SPDX-License-Identifier: BSD-3-Clause
// Private to libsketch: what the exchange formats (Slicer markups, PickPoints, Web Annotation)
// share: the annotations in the order they are written, units and coordinate systems.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "sketch/document/document.h"
#include "sketch/document/exports.h"

namespace sketch::interop {

/// The key of our extension object in Slicer markups files (root and each markup).
inline constexpr const char* kExtension = "sketch3d";
/// The extension's version (the root object's "version").
inline constexpr int kExtensionVersion = 1;

/// One annotation as the exchange formats write it: a markup, or one curve (a surface curve,
/// or one piece of a drawn stroke).
struct Item {
  int id = 0;  ///< as number_annotations() would give it
  const AnnotationInfo* info = nullptr;
  Color color;
  const Markup* markup = nullptr;  ///< set for landmarks, lines and angles
  // Curves:
  std::string origin;  ///< "drawn" for a drawn stroke, else the curve's origin
  bool closed = false;
  /// The bound polyline; a piece without one has its evaluated curve here, unbound.
  std::vector<SurfaceHit> points;
  const std::optional<RegionSide>* region = nullptr;
  int piece = -1;  ///< the piece of a drawn stroke of several pieces, else -1
};

/// Every annotation, in id order (the pieces of a stroke in order).
std::vector<Item> export_items(const Document& document, const ExportOptions& options);

/// "mm" per unit: um, mm, cm, m, in; nullopt for "" and anything else.
std::optional<double> unit_in_mm(const std::string& unit);

/// `p` in the coordinate system `to` ("LPS" or "RAS"): x and y negated when it differs.
Vec3d convert_system(const Vec3d& p, const std::string& from, const std::string& to);

/// Throws std::invalid_argument unless `system` is "LPS" or "RAS".
void check_system(const std::string& system);

/// The file name of a document mesh (its path's last part), "" without meshes.
std::string mesh_file_name(const Document& document, int surface);

/// The mesh a markup's or curve's points are bound to first (-1 when none).
int first_mesh(const Document& document, const Item& item);

}  // namespace sketch::interop
