// SPDX-License-Identifier: BSD-3-Clause
// Regions: the surface patch a closed curve encloses on a mesh, cut out exactly. Triangles the
// curve crosses are split along it (in double), so the region's area is the area of the
// enclosed patch of the mesh itself, and the cut mesh can be exported with, per face, which
// region it belongs to and which original triangle it came from.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <vector>

#include "sketch/annotations/surface_path.h"
#include "sketch/strokes/scene.h"

namespace sketch {

/// Which side of the closed curve is the region.
struct RegionSide {
  /// When set: the side holding this point (a point on the same mesh). Otherwise: the side of
  /// smaller area.
  std::optional<SurfaceHit> seed;
  bool operator==(const RegionSide&) const = default;
};

/// A closed curve that does not bound a region: it is not closed, leaves the mesh, crosses
/// itself, or does not separate the surface (it runs around a handle), or it goes through an
/// edge shared by three or more triangles in a way that leaves its sides undefined (along
/// that edge, or through three of its triangles). The message says which, and where.
struct RegionError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// The mesh cut along one closed curve. Vertices are world coordinates in double.
struct CutMesh {
  std::vector<Vec3d> points;
  std::vector<std::array<std::uint32_t, 3>> triangles;
  std::vector<std::uint8_t> inside;            ///< per triangle: 1 in the region
  std::vector<std::uint32_t> source_triangle;  ///< per triangle: the mesh triangle it came from
};

struct Region {
  int surface = -1;            ///< the mesh
  double area = 0;             ///< world area of the enclosed patch
  double perimeter = 0;        ///< world length of the closed curve
  double complement_area = 0;  ///< world area of the rest of the curve's connected component
  /// Mesh triangles wholly inside, and the triangles the curve splits into pieces on both
  /// sides (for display and cache), both ascending. A triangle the curve only touches (along
  /// an edge, or at points of its edges) is not split: it is inside or not, as a whole.
  std::vector<std::uint32_t> inside_triangles;
  std::vector<std::uint32_t> split_triangles;
  /// The whole mesh, cut, with the inside flags: the triangles in mesh order, each one the
  /// curve does not touch as it is, the others replaced by their pieces (same winding); its
  /// first points are the mesh's vertices (same numbering), then the curve's points that are
  /// not mesh vertices. Unusable triangles (triangle_usable() false) are left out.
  CutMesh cut;
};

// Scans that are not clean manifolds. A doubled face (a triangle with the same three vertices
// as another, in either winding) is the same surface as its lowest-numbered copy: both are on
// the same side, in the triangle lists and in the cut mesh (a split copy gets the same pieces
// in its own winding), but its area is counted once, in `area` and `complement_area`; curve
// points and seeds may be bound to either copy. At an edge shared by three or more distinct
// faces, the surface goes on across it only between the two faces the curve goes through
// there; every other face on that edge (a fin, another sheet), and all of them at such an
// edge the curve does not cross, are left apart there: a fin reached only through such an
// edge belongs to neither side and is in neither area.

/// What cut_region() builds besides the measures and the triangle lists. The cut mesh holds
/// every triangle of the mesh, so it costs time and memory in proportion to the whole mesh;
/// the areas alone cost in proportion to the curve's connected part of it.
enum class RegionDetail { cut_mesh, area_only };

/// Cuts the mesh of `path` (a closed SurfacePath on one mesh of the scene) and measures the
/// side chosen by `side`. Uses scene.adjacency(). Throws RegionError. With
/// RegionDetail::area_only, `cut` stays empty.
Region cut_region(const Scene& scene, const SurfacePath& path, const RegionSide& side = {},
                  RegionDetail detail = RegionDetail::cut_mesh);

}  // namespace sketch
