// SPDX-License-Identifier: BSD-3-Clause
// Reading STL meshes (binary and ASCII), with identical vertices merged so that the surface is
// connected, as VTK's vtkSTLReader makes it.
#pragma once

#include <string>
#include <string_view>

#include "sketch/cancel.h"
#include "sketch/mesh/mesh.h"
#include "sketch/mesh/mesh_file_error.h"

namespace sketch {

/// Parses a whole STL file held in memory.
///
/// Binary (an 80-byte header, a little-endian uint32 triangle count, then 50 bytes a triangle:
/// normal, three vertices, attribute) when the size is exactly 84 + 50 x count, even if the
/// header starts with "solid" as many exporters write it. Otherwise ASCII when the file starts
/// with "solid" and looks like text: `solid [name]`, then per triangle `facet normal nx ny nz`,
/// `outer loop`, three `vertex x y z`, `endloop`, `endfacet`, and `endsolid [name]`; several
/// solids may follow each other, keywords are case-insensitive, line ends may be CRLF, and
/// `color` lines (some exporters) are skipped. Normals are not used.
///
/// Corners with equal coordinates (exact equality, 0 equals -0) become one vertex, numbered in
/// order of first appearance; a triangle two of whose corners merge is dropped. This gives the
/// vertices and triangles vtkSTLReader gives (with its default merging), so triangle ids of
/// documents made when the app read STL through VTK still hold. NaN coordinates are kept (each
/// such corner its own vertex; validate_mesh reports them), finite ones beyond kMaxCoordinate
/// are an error. ASCII coordinates are read in double and merged as read; binary ones are
/// floats. Vertices are stored with set_world_positions (georeferenced scans keep precision).
///
/// Throws MeshFileError starting with `name`, naming the byte offset (binary) or the line
/// (ASCII) and what is wrong: an empty file, a triangle count that does not match the size, a
/// file cut off inside a triangle, an unexpected word. `cancel` (optional) is polled at the
/// start and every 65536 triangles; Cancelled is thrown when it asks to stop.
TriangleMesh read_stl_buffer(std::string_view bytes, const std::string& name,
                             const CancelToken* cancel = nullptr);
/// read_stl_buffer on the file at `path`, read into memory 4 MiB at a time (`cancel` polled
/// between pieces); errors name `path`.
TriangleMesh read_stl_file(const std::string& path, const CancelToken* cancel = nullptr);

}  // namespace sketch
