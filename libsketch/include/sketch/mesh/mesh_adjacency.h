// SPDX-License-Identifier: BSD-3-Clause
// Which triangle lies across each edge of a mesh: built once per mesh, used to walk curves
// along the surface and to cut regions out of it.
#pragma once

#include <array>
#include <cstdint>
#include <utility>
#include <vector>

#include "sketch/bvh/huge_page_allocator.h"
#include "sketch/cancel.h"
#include "sketch/mesh/mesh.h"

namespace sketch {

/// Edge e of triangle k runs from corner e to corner (e + 1) % 3 of mesh.triangles[k].
/// neighbour(k, e) is the triangle across that edge, or kNoTriangle on a boundary, on a
/// non-manifold edge (three or more triangles share it) and for triangles that are not
/// usable (triangle_usable() false, or an index out of range). Triangle ids are the mesh's own
/// (file order). Two triangles are neighbours when they share two vertex indices (whatever
/// their windings); positions are not compared, so duplicated vertices make a seam.
class MeshAdjacency {
 public:
  static constexpr std::uint32_t kNoTriangle = 0xffffffffu;

  MeshAdjacency() = default;
  /// O(triangles + vertices) time and memory (a bucket sort of the edges by their lower
  /// vertex); `cancel` is polled every 65536 items, as the other mesh passes do. Throws
  /// std::length_error for meshes of more than kMaxTriangles triangles.
  explicit MeshAdjacency(const TriangleMesh& mesh, const CancelToken* cancel = nullptr);

  /// Edges are numbered 3 k + e in 32 bits.
  static constexpr std::size_t kMaxTriangles = 0x55555554u;

  std::uint32_t neighbour(std::size_t triangle, int edge) const {
    const std::uint32_t h = across_[triangle][static_cast<std::size_t>(edge)];
    return h == kNoTriangle ? kNoTriangle : h / 3;
  }
  /// The edge of `neighbour(triangle, edge)` that is the same mesh edge; -1 when there is no
  /// neighbour.
  int neighbour_edge(std::size_t triangle, int edge) const {
    const std::uint32_t h = across_[triangle][static_cast<std::size_t>(edge)];
    return h == kNoTriangle ? -1 : static_cast<int>(h % 3);
  }
  std::size_t triangle_count() const { return across_.size(); }
  /// At an edge shared by three or more usable triangles (non-manifold, so without a
  /// neighbour): the other triangles' edges that are the same mesh edge, as 3 k + e, appended
  /// to `out`. Nothing for any other edge. `mesh` is the mesh this was built from.
  void others_on_edge(const TriangleMesh& mesh, std::size_t triangle, int edge,
                      std::vector<std::uint32_t>& out) const;

 private:
  /// Per triangle and edge: the edge across, as 3 * neighbour + its edge, or kNoTriangle.
  /// Huge-page backed: on a large mesh, faulting fresh pages in costs more than the build.
  std::vector<std::array<std::uint32_t, 3>, HugePageAllocator<std::array<std::uint32_t, 3>>>
      across_;
  /// The edges of non-manifold mesh edges, sorted: (lower vertex << 32 | higher vertex, 3 k + e).
  std::vector<std::pair<std::uint64_t, std::uint32_t>> nonmanifold_;
};

}  // namespace sketch
