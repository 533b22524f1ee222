// Triangle meshes as the core sees them: float positions and index triples.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "sketch/bbox.h"
#include "sketch/vec.h"

namespace sketch {

struct TriangleMesh {
  std::vector<Vec3f> positions;
  /// Triangle k is the k-th triangle in file order, after fan triangulation of polygons
  /// (a polygon a b c d ... gives a b c, a c d, ...).
  std::vector<std::array<std::uint32_t, 3>> triangles;

  std::size_t triangle_count() const { return triangles.size(); }
  BBox bounds() const;
  BBox triangle_bounds(std::size_t k) const;
  /// Appends the fan triangulation of one polygon given by vertex indices.
  void add_polygon(const std::uint32_t* indices, std::size_t count);
};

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
/// reports what the BVH will skip.
MeshReport validate_mesh(const TriangleMesh& mesh);

/// True for a triangle that can be hit: finite vertices, three distinct indices, nonzero area.
bool triangle_usable(const TriangleMesh& mesh, std::size_t k);

}  // namespace sketch
