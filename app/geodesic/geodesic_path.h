// SPDX-License-Identifier: GPL-3.0-or-later
// Exact polyhedral shortest paths (geodesics) over a sketch TriangleMesh, through CGAL's
// Surface_mesh_shortest_path (GPL, hence outside libsketch). The result is a bound SurfacePath:
// every point names a triangle and barycentrics, consecutive points share a triangle.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <stdexcept>

#include "sketch/annotations/surface_path.h"
#include "sketch/geodesics/mesh_point.h"
#include "sketch/geometry/affine_transform.h"
#include "sketch/mesh/mesh.h"

namespace sketch::geodesic {

using sketch::MeshPoint;  ///< (triangle, b1, b2), as a SurfaceHit binds it

/// No shortest path: a point names no triangle the geodesic mesh holds, or the points lie on
/// different connected parts of it.
struct GeodesicError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// What building the CGAL mesh left out. Left-out triangles are cuts: a path never crosses
/// them, and a point on one has no path.
struct GeodesicMeshReport {
  std::size_t degenerate_faces = 0;  ///< not triangle_usable(): repeated vertex, zero area, NaN
  /// Faces CGAL's Surface_mesh cannot hold in either orientation: a third face on an edge
  /// (non-manifold edge), a face that would pinch a vertex, a doubled face.
  std::size_t non_manifold_faces = 0;
  std::size_t faces_left_out() const { return degenerate_faces + non_manifold_faces; }
};

/// A TriangleMesh converted once into CGAL's Surface_mesh (its own frame: the float positions
/// as doubles, without the origin), with the maps between our triangle indices and CGAL's
/// faces. Built once per mesh and reused for every path. Faces are added in file order; a face
/// that does not fit is tried reversed, then left out (report()). `mesh` must outlive it.
class GeodesicMesh {
 public:
  explicit GeodesicMesh(const TriangleMesh& mesh);
  ~GeodesicMesh();
  GeodesicMesh(const GeodesicMesh&) = delete;
  GeodesicMesh& operator=(const GeodesicMesh&) = delete;

  const TriangleMesh& mesh() const { return *mesh_; }
  const GeodesicMeshReport& report() const { return report_; }
  /// Whether triangle k is in the CGAL mesh (false for a left-out face or an index out of range).
  bool holds(std::int64_t triangle) const;

  struct Impl;  ///< the CGAL side (geodesic_path.cpp)
  const Impl& impl() const { return *impl_; }

 private:
  const TriangleMesh* mesh_;
  GeodesicMeshReport report_;
  std::unique_ptr<Impl> impl_;
};

/// Where the mesh's own frame sits in the world (Scene::placement) and which scene surface
/// the path's points name.
struct PathFrame {
  AffineTransform placement = AffineTransform::identity();
  int surface = 0;
};

struct GeodesicPath {
  /// from, then each edge crossing and vertex passed, then to. A crossing is bound to the
  /// triangle the path leaves there (the segment before it lies in that triangle), as
  /// SurfacePath says; points carry world positions and world unit normals (winding order).
  SurfacePath path;
  /// The polyline's world length (path.length()). The path is the shortest in the mesh's own
  /// frame, so for a placement that is not a similarity it is not the world's shortest.
  double length = 0;
};

/// The exact shortest path over the surface from `from` to `to`. Throws GeodesicError when a
/// point is on no triangle the mesh holds, or the two are on different connected parts.
GeodesicPath shortest_path(const GeodesicMesh& mesh, const MeshPoint& from, const MeshPoint& to,
                           const PathFrame& frame = {});

/// CGAL's sequence tree grown from one fixed point over a GeodesicMesh, kept: the exact path
/// from that point to any other is then a walk back through the tree, milliseconds, with no new
/// solve. What dragging a point next to a fixed one needs. `mesh` must outlive it.
class SourceTree {
 public:
  SourceTree(const GeodesicMesh& mesh, const MeshPoint& source);  ///< the slow part
  ~SourceTree();
  SourceTree(const SourceTree&) = delete;
  SourceTree& operator=(const SourceTree&) = delete;
  /// The exact path between the fixed point and `other` (the fixed point first, unless
  /// `other_first`), bound as shortest_path() binds it. Throws GeodesicError as it does.
  GeodesicPath path(const MeshPoint& other, bool other_first, const PathFrame& frame = {}) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// The shortest path through `stops` in order (at least two): legs joined at the stops, each
/// stop recorded once.
GeodesicPath shortest_path(const GeodesicMesh& mesh, std::span<const MeshPoint> stops,
                           const PathFrame& frame = {});

}  // namespace sketch::geodesic
