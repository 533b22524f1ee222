// SPDX-License-Identifier: BSD-3-Clause
// Reading Wavefront OBJ meshes in double precision.
#pragma once

#include <istream>
#include <string>

#include "sketch/cancel.h"
#include "sketch/mesh/mesh.h"
#include "sketch/mesh/mesh_file_error.h"

namespace sketch {

/// Reads the `v` and `f` statements of an OBJ file; every other statement (vt, vn, g, o, s,
/// usemtl, mtllib, l, p, curves, ...) is skipped.
/// - `v x y z [w]` (or `v x y z r g b [a]`): x y z are read in double and the mesh is stored
///   with set_world_positions, so georeferenced coordinates keep their precision; the extra
///   values must be numbers but are ignored. NaN and infinity are kept as non-finite vertices.
/// - `f` with v, v/vt, v//vn or v/vt/vn corners (only v is used), 1-based; a negative index
///   counts back from the last vertex defined above the face (-1 is that vertex). A positive
///   index may refer to a vertex defined further down the file. Faces are fan-triangulated in
///   file order (a b c d gives a b c, a c d), so triangle k is the k-th triangle of the file,
///   as vtkOBJReader + to_triangle_mesh number them (tests/vtk/obj_vs_vtk_test.cpp lists where
///   VTK 9.1 differs).
/// - `#` starts a comment up to the end of the line; a line ending in `\` continues on the
///   next; CRLF line endings and a UTF-8 byte order mark are accepted.
/// Throws MeshFileError "NAME:LINE: what" for a malformed number or face corner, a vertex with
/// fewer than 3 coordinates, a coordinate beyond kMaxCoordinate, a face with fewer than 3
/// vertices, a vertex index 0 or out of range (checked at the end of the file for positive
/// indices). A file without vertices or faces is not an error: the mesh is then empty.
/// `cancel` (optional) is polled at the start and every 65536 statements; Cancelled is thrown
/// when it asks to stop.
TriangleMesh read_obj(std::istream& in, const std::string& name,
                      const CancelToken* cancel = nullptr);
TriangleMesh read_obj_file(const std::string& path, const CancelToken* cancel = nullptr);

}  // namespace sketch
