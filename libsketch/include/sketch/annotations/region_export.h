// SPDX-License-Identifier: BSD-3-Clause
// Writing regions: the cut mesh with, per face, the region it belongs to and the mesh triangle
// it came from, as VTK XML PolyData, PLY or OBJ; or one region alone.
#pragma once

#include <cstdint>
#include <ostream>
#include <span>
#include <string>

#include "sketch/annotations/region.h"

namespace sketch {

enum class RegionFormat { vtp, ply, obj };

/// From a file name's ending (.vtp, .ply, .obj); throws std::invalid_argument otherwise.
RegionFormat region_format_of(const std::string& path);

struct RegionExport {
  int id = 1;  ///< written as the `region` value of inside faces (0 outside)
  /// Only the inside faces (and the points they use): the region alone as a mesh.
  bool inside_only = false;
  /// When not empty, the `region` value of each face of the cut (several regions at once,
  /// RegionSetCut::region) in place of `id`; OBJ then has a group per region.
  std::span<const std::int32_t> regions;
};

/// VTK XML PolyData (ASCII), points in Float64; cell data `region` (Int32) and
/// `source_triangle` (Int64).
void write_region_vtp(const CutMesh& cut, const RegionExport& what, std::ostream& out);
/// Binary little-endian PLY: vertex x y z double; face vertex_indices, region (int),
/// source_triangle (int).
void write_region_ply(const CutMesh& cut, const RegionExport& what, std::ostream& out);
/// OBJ (no face data: OBJ has none); with inside_only false, inside faces are in group
/// "region_<id>" and the rest in "outside".
void write_region_obj(const CutMesh& cut, const RegionExport& what, std::ostream& out);

/// Writes `path` atomically in the format of its ending. Throws std::runtime_error naming it.
void export_region(const CutMesh& cut, const RegionExport& what, const std::string& path);

}  // namespace sketch
