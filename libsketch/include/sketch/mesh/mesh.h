// SPDX-License-Identifier: BSD-3-Clause
// Triangle meshes as the core sees them: float positions relative to a double origin, and
// index triples.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "sketch/cancel.h"
#include "sketch/geometry/bbox.h"
#include "sketch/geometry/vec.h"

namespace sketch {

/// Largest coordinate magnitude a mesh file or ray file may hold (readers refuse larger values
/// with the file and line): any such point, taken relative to a mesh origin inside the same
/// bounds, still fits a float.
inline constexpr double kMaxCoordinate = 1e38;

struct TriangleMesh {
  /// Where the mesh's own frame sits in the file's coordinates: vertex i is at
  /// origin + positions[i]. Georeferenced scans (UTM-like coordinates in the millions) keep
  /// their precision this way; meshes near the world origin have origin (0, 0, 0). The BVH
  /// works on `positions` alone, in the mesh's own frame.
  Vec3d origin{};
  std::vector<Vec3f> positions;
  /// Triangle k is the k-th triangle in file order, after fan triangulation of polygons
  /// (a polygon a b c d ... gives a b c, a c d, ...).
  std::vector<std::array<std::uint32_t, 3>> triangles;

  std::size_t triangle_count() const { return triangles.size(); }
  /// Vertex i in the file's (world) coordinates, in double.
  Vec3d world_position(std::size_t i) const { return origin + Vec3d(positions[i]); }
  /// Bounds of the finite vertices in the mesh's own frame.
  BBox bounds() const;
  /// bounds() in world coordinates (origin added in double).
  WorldBounds world_bounds() const;
  BBox triangle_bounds(std::size_t k) const;
  /// Appends the fan triangulation of one polygon given by vertex indices.
  void add_polygon(const std::uint32_t* indices, std::size_t count);
};

/// The origin a mesh with these world bounds of its finite vertices is stored relative to.
/// (0, 0, 0) while the box's centre is no farther from the world origin than the box is large
/// (the floats then lose nothing that matters); otherwise the centre rounded to a multiple of
/// a power of ten below the box's largest side (at least 1), so the origin reads as a round
/// number: a 150-unit scan near (500123, 4000456, 130) gets (500100, 4000500, 100).
Vec3d choose_origin(const WorldBounds& bounds);

/// Sets mesh.positions from world positions: mesh.origin = choose_origin(their bounds), and
/// each position is stored as the float nearest to (world - origin), computed in double.
/// Non-finite vertices stay non-finite. Throws std::range_error when a finite vertex is farther
/// than kMaxCoordinate from the world origin. `cancel` (optional) is polled every 65536
/// vertices of each pass.
void set_world_positions(TriangleMesh& mesh, std::span<const Vec3d> world,
                         const CancelToken* cancel = nullptr);

/// What mesh validation found. Triangles are never removed (that would renumber them, and
/// triangle ids are part of the contract); bad ones are skipped by the BVH and never hit.
struct MeshReport {
  std::size_t non_finite_vertices = 0;   ///< NaN or infinite coordinates
  std::size_t unusable_triangles = 0;    ///< triangles touching a non-finite vertex
  std::size_t degenerate_triangles = 0;  ///< zero area or a repeated vertex
  std::size_t unused_vertices = 0;
  /// One human-readable line, empty when there is nothing to warn about.
  std::string warning() const;
};

/// Throws std::runtime_error when an index is out of range (the mesh is unusable); otherwise
/// reports what the BVH will skip. `cancel` (optional) is polled at the start and every 65536
/// vertices and triangles of each pass; Cancelled is thrown when it asks to stop.
MeshReport validate_mesh(const TriangleMesh& mesh, const CancelToken* cancel = nullptr);

/// True for a triangle that can be hit: finite vertices, three distinct indices, nonzero area.
bool triangle_usable(const TriangleMesh& mesh, std::size_t k);

}  // namespace sketch
