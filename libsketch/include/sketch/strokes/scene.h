// SPDX-License-Identifier: BSD-3-Clause
// The drawing surfaces: drawing planes and meshes (mesh + BVH + transform), and the closest hit
// of a ray across them.
#pragma once

#include <cstddef>
#include <limits>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "sketch/bvh/mesh_bvh.h"
#include "sketch/geometry/affine_transform.h"
#include "sketch/geometry/plane.h"
#include "sketch/geometry/ray.h"
#include "sketch/mesh/mesh.h"
#include "sketch/mesh/mesh_adjacency.h"
#include "sketch/strokes/surface_hit.h"

namespace sketch {

enum class SurfaceKind { mesh, plane };

/// Which surfaces a ray may land on. Empty `only` means every surface of the allowed kinds.
struct SurfaceFilter {
  bool meshes = true;
  bool planes = true;
  std::vector<int> only;

  static SurfaceFilter meshes_only() { return {true, false, {}}; }
  static SurfaceFilter planes_only() { return {false, true, {}}; }
  bool allows(int surface, SurfaceKind kind) const;
};

/// What snap() may bind a point to.
struct SnapOptions {
  /// Farthest a point may be from the surface it snaps to (world units).
  double max_distance = std::numeric_limits<double>::infinity();
  /// When nonzero, only triangles whose normal (either side) is within max_normal_angle_deg
  /// of this direction (world) are candidates: a curve drawn on the outside of a thin wall
  /// stays on that side.
  Vec3d normal{};
  double max_normal_angle_deg = 90;
  /// Which meshes (planes are never snapped to).
  SurfaceFilter filter = SurfaceFilter::meshes_only();
};

/// A point bound to a mesh: the surface point (surface, triangle, barycentrics, point and unit
/// normal, facing the query point) and how far the query was from it.
struct SnappedPoint {
  SurfaceHit hit;  ///< hit.t is unused (0)
  double residual = 0;
};

/// Surfaces are numbered 0, 1, 2, ... in the order they are added, meshes and planes alike.
/// A mesh's BVH is built once in its own frame (its float positions, relative to its origin);
/// rays are moved into that frame in double and only then rounded, so changing a mesh's
/// transform never rebuilds anything and a scan far from the world origin keeps its precision.
/// A mesh's transform maps the file's coordinates (origin + positions) to the world.
class Scene {
 public:
  int add_mesh(std::shared_ptr<const TriangleMesh> mesh,
               const AffineTransform& transform = AffineTransform::identity(),
               const MeshBvh::Options& options = {});
  /// Shares a BVH built elsewhere (it must have been built over `mesh`).
  int add_mesh(std::shared_ptr<const TriangleMesh> mesh, std::shared_ptr<const MeshBvh> bvh,
               const AffineTransform& transform = AffineTransform::identity());
  int add_plane(const DrawingPlane& plane);

  int surface_count() const { return static_cast<int>(surfaces_.size()); }
  SurfaceKind kind(int surface) const { return at(surface).kind; }
  const TriangleMesh& mesh(int surface) const;
  const DrawingPlane& plane(int surface) const;
  void set_plane(int surface, const DrawingPlane& plane);
  const AffineTransform& transform(int surface) const { return at(surface).transform; }
  /// Where a mesh's own frame (its float positions) sits in the world: transform(surface)
  /// after the translation by the mesh's origin. Renderers place the mesh's actor with it.
  const AffineTransform& placement(int surface) const { return at(surface).placement; }
  /// Moves a mesh (throws std::invalid_argument for a singular transform or a plane).
  void set_transform(int surface, const AffineTransform& transform);
  /// Which triangle lies across each edge of a mesh (throws std::invalid_argument for a plane).
  /// Built on first use, once per mesh, whichever thread asks first (the others wait); copies
  /// of the scene share it, and moving the mesh keeps it.
  const MeshAdjacency& adjacency(int surface) const;

  /// Closest hit with t > 0 over the surfaces the filter allows.
  std::optional<SurfaceHit> intersect(const RayD& ray, const SurfaceFilter& filter = {}) const;
  /// intersect() of each ray, in order (out.size() >= rays.size()), with the rays on each mesh
  /// traced together (MeshBvh::closest_hits_coherent): much faster for a stroke's rays.
  void intersect_all(std::span<const RayD> rays, std::span<std::optional<SurfaceHit>> out,
                     const SurfaceFilter& filter = {}) const;

  /// The world point and normal of a recorded attachment, with the surface's current transform
  /// (a mesh point follows its mesh exactly). Returns nullopt when the attachment does not name
  /// a triangle of that mesh. Planes and the view plane have no attachment to follow. The
  /// normal follows the triangle's winding (callers orient it towards their viewer).
  std::optional<SurfaceHit> reattach(const SurfaceHit& hit) const;

  /// Snap-to-surface: the nearest point of the allowed meshes to `point` (world), through each
  /// mesh's BVH (MeshBvh::closest_point), with the options' distance and normal tests; of
  /// equally near points the lowest surface, then the lowest triangle wins. Exact up to double
  /// rounding for meshes whose transform is a similarity (rotation, uniform scale,
  /// translation: every placement a scan gets from the app); for a transform that shears or
  /// scales unevenly, the nearest point is searched in the mesh's own frame, which is then
  /// only close to the world's nearest. nullopt when nothing is within max_distance.
  std::optional<SnappedPoint> snap(const Vec3d& point, const SnapOptions& options = {}) const;

 private:
  struct AdjacencyCache;
  struct Surface {
    SurfaceKind kind;
    std::shared_ptr<const TriangleMesh> mesh;
    std::shared_ptr<const MeshBvh> bvh;
    AffineTransform transform;  ///< file coordinates -> world, as the user set it
    /// The mesh's own frame -> world: transform * translation(mesh->origin), so a recentred
    /// scan's large offset is applied in double, never in the floats.
    AffineTransform placement;
    AffineTransform inverse;  ///< world -> the mesh's own frame
    DrawingPlane plane;
    std::shared_ptr<AdjacencyCache> adjacency;  ///< meshes only: built by adjacency()
  };
  static Surface mesh_surface(std::shared_ptr<const TriangleMesh> mesh,
                              std::shared_ptr<const MeshBvh> bvh, const AffineTransform& transform);
  const Surface& at(int surface) const;
  /// `ray` in the mesh's own frame, bounded by t_max when finite.
  static Ray local_ray(const Surface& s, const RayD& ray, double t_max);
  std::vector<Surface> surfaces_;
};

}  // namespace sketch
