// SPDX-License-Identifier: BSD-3-Clause
// Reading PLY meshes (ASCII, binary little and big endian) in the precision the file has.
#pragma once

#include <istream>
#include <string>
#include <string_view>

#include "sketch/cancel.h"
#include "sketch/mesh/mesh.h"
#include "sketch/mesh/mesh_file_error.h"

namespace sketch {

/// Parses a whole PLY file held in memory (ascii, binary_little_endian or binary_big_endian
/// 1.0). Vertex x, y, z (of any numeric type: float, double or integer) are read in double and
/// stored with set_world_positions, so double coordinates far from the world origin keep their
/// precision; NaN and infinite coordinates are kept, finite ones beyond kMaxCoordinate are an
/// error. Faces are the face element's `vertex_indices` (or `vertex_index`) list, of any
/// integer type, fan-triangulated in file order with add_polygon (a face of fewer than 3
/// indices adds no triangle, as with VTK's reader). Other properties and elements are skipped.
/// An ASCII body has one item per line (blank lines are skipped).
/// Throws MeshFileError starting with `name`, naming the line (header, ASCII body) or the byte
/// offset (binary body), the element and item ("face 17 of 200") and what is wrong.
/// `cancel` (optional) is polled at the start and every 65536 items; Cancelled is thrown when
/// it asks to stop.
TriangleMesh read_ply_buffer(std::string_view bytes, const std::string& name,
                             const CancelToken* cancel = nullptr);
/// read_ply_buffer on everything left in `in` (`cancel` is also polled between 64 KiB reads).
TriangleMesh read_ply(std::istream& in, const std::string& name,
                      const CancelToken* cancel = nullptr);
/// read_ply_buffer on the file at `path`, memory-mapped where the system allows (else read
/// into one buffer, `cancel` polled every 8 MiB); errors name `path`.
TriangleMesh read_ply_file(const std::string& path, const CancelToken* cancel = nullptr);

}  // namespace sketch
