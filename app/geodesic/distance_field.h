// SPDX-License-Identifier: GPL-3.0-or-later
// Geodesic distance fields over a sketch TriangleMesh: the distance from a set of source
// points to every vertex, through CGAL's Heat_method_3 (GPL, hence outside libsketch), in its
// intrinsic Delaunay variant. Approximate (the heat method), unlike shortest_path().
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "geodesic/geodesic_path.h"

namespace sketch::geodesic {

/// Where a source point went: Heat_method_3 only takes vertices as sources.
struct SourceVertex {
  std::uint32_t vertex = 0;  ///< our vertex index (TriangleMesh::positions)
  double moved = 0;          ///< how far the point moved to get there (the mesh's own frame)
};

/// The per-mesh precomputation of the heat method, built once and reused for every field:
/// the CGAL Surface_mesh (the same faces GeodesicMesh keeps, counted in report()), its
/// intrinsic Delaunay triangulation and the two sparse Cholesky factorisations
/// (CGAL::Heat_method_3::Surface_mesh_geodesic_distances_3<..., Intrinsic_Delaunay>).
/// Distances are in the mesh's own frame (its float positions, without `origin`); `mesh` must
/// outlive it.
///
/// Sources: a point inside a triangle is moved to the nearest corner of that triangle (in the
/// mesh's frame), so the field is the distance from that vertex; the move is returned
/// (source_vertex(), `snapped`) so a caller can report it. The move keeps the factorisation
/// valid: inserting the point would change the mesh and need a new precomputation.
class DistanceField {
 public:
  /// Builds the CGAL mesh and the heat method's factorisation (the slow part).
  explicit DistanceField(const TriangleMesh& mesh);
  ~DistanceField();
  DistanceField(const DistanceField&) = delete;
  DistanceField& operator=(const DistanceField&) = delete;

  /// The variant of Heat_method_3 in use: "Intrinsic_Delaunay".
  static const char* variant();

  const TriangleMesh& mesh() const { return *mesh_; }
  /// Faces left out of the CGAL mesh (as GeodesicMesh counts them): they carry no distance.
  const GeodesicMeshReport& report() const { return report_; }
  bool holds(std::int64_t triangle) const;
  /// Whether vertex v is in the CGAL mesh (used by a face it holds).
  bool holds_vertex(std::uint32_t v) const;
  std::size_t vertices_held() const;
  /// Connected parts of the CGAL mesh; part_of() is -1 for a vertex it does not hold.
  std::size_t part_count() const;
  std::int32_t part_of(std::uint32_t v) const;

  /// The corner of p's triangle nearest to p. Throws GeodesicError when the mesh does not
  /// hold that triangle.
  SourceVertex source_vertex(const MeshPoint& p) const;

  /// One distance per vertex of the TriangleMesh (positions.size()): the geodesic distance to
  /// the nearest source, each source first moved to the nearest corner of its triangle
  /// (`snapped`, when given, receives where each went). NaN for vertices the CGAL mesh does
  /// not hold and for vertices on parts that have no source. Several sources are solved
  /// together (one heat flow from all of them). Throws GeodesicError for no source or a
  /// source on a triangle the mesh does not hold.
  std::vector<double> distances_from(std::span<const MeshPoint> sources,
                                     std::vector<SourceVertex>* snapped = nullptr);
  /// The same from vertices (our indices); each must be held (else GeodesicError).
  std::vector<double> distances_from_vertices(std::span<const std::uint32_t> vertices);

  struct Impl;  ///< the CGAL side (distance_field.cpp)

 private:
  const TriangleMesh* mesh_;
  GeodesicMeshReport report_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace sketch::geodesic
