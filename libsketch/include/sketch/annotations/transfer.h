// SPDX-License-Identifier: BSD-3-Clause
// Moving a document's annotations onto another version of its scan (re-meshed, decimated,
// re-registered): every point bound to the old mesh is carried by the registration and snapped
// onto the new mesh, its binding recomputed; what cannot be moved is flagged, never dropped.
//
// What moves, and how:
// - The registration is an affine map `transform` from the document's world to the world of
//   the new mesh (identity: the new mesh lies where the old one did, with the same document
//   transform). Every world coordinate of the document goes through it: points on other
//   meshes (whose transforms become transform * old), planes, free points, the cameras of
//   drawn strokes. Only the points bound to the old mesh are snapped.
// - A point bound to the old mesh is mapped by `transform`, then snapped (Scene::snap) onto the
//   new mesh within max_distance. The snap is rejected when the new triangle's normal differs
//   from the old one by more than max_normal_angle_deg (both taken from the triangles'
//   winding, so the far side of a thin wall is never taken for the near one). A rejected
//   point is flagged: it keeps its (mapped) position and normal, unbound (kViewPlane), since
//   its old triangle and barycentrics mean nothing on the new mesh; the input document keeps
//   the old binding.
// - Landmarks, lines and angles: each control point with a position, as above.
// - Curves without samples (SurfaceCurve): every point of the bound polyline is a point of the
//   transfer (its index in the polyline). The polyline is then made whole again on the new
//   mesh: consecutive points on different triangles are joined by walk_between in the plane
//   through both and their mean normal (as imported curves and close_path are joined), the
//   shorter way round; a join that cannot be walked stays straight and is counted in
//   straight_joins. Re-walking between the moved points (rather than between a few control
//   points) keeps the curve's own shape, geodesic or drawn, on the new surface.
// - Drawn strokes: the sample hits (projection.points) are the points of the transfer (their
//   sample index); the curve is refitted from them (refit). Each piece's bound polyline is
//   moved point by point and re-walked as a curve's is; when one of its points is flagged or a
//   join fails, the piece is rebuilt from its moved sample hits, walked the same way; when
//   that fails too it gets an empty path (the state draw_stroke leaves for a piece whose walk
//   failed), counted in dropped_paths. trace_piece (the camera-swept walk) is not used: after
//   a re-registration the stroke's samples no longer lie on the swept section of the new mesh.
// - Region seeds are moved like points (a seed that cannot be moved is dropped: the region
//   then takes the smaller side) and are not counted.
// Afterwards the document's entry for the mesh is the new mesh: mesh_path and its content hash
// (file_content_hash) when given, and the target scene's transform of the new mesh.
#pragma once

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "sketch/document/document.h"
#include "sketch/geometry/affine_transform.h"
#include "sketch/strokes/scene.h"

namespace sketch {

struct TransferOptions {
  /// Farthest (world units of the new mesh) a mapped point may be from the new mesh.
  /// nullopt: 1% of the diagonal of the new mesh's bounds in its world.
  std::optional<double> max_distance;
  /// Largest angle between the old and the new triangle's normals (winding) at a point.
  double max_normal_angle_deg = 60;
  /// The document's world -> the new mesh's world (must be invertible).
  AffineTransform transform = AffineTransform::identity();
  /// The new mesh's file: becomes the document mesh's path, its hash the file's content hash.
  /// Empty: the path is kept and the hash cleared (unknown).
  std::filesystem::path mesh_path;
};

enum class TransferOutcome {
  moved,         ///< snapped onto the new mesh
  too_far,       ///< farther than max_distance from the new mesh (or no mesh there)
  normal_flips,  ///< nearest place's normal differs by more than max_normal_angle_deg
};

/// "moved", "farther than the maximum distance", "normal differs by more than the maximum".
const char* transfer_outcome_text(TransferOutcome outcome);

struct TransferredPoint {
  int annotation = 0;     ///< the annotation's id
  std::string label;      ///< its label
  std::string kind;       ///< "stroke", "curve", "landmarks", "line", "angle"
  std::size_t index = 0;  ///< control point, polyline point or sample index in the annotation
  TransferOutcome outcome = TransferOutcome::moved;
  /// Distance from the mapped point to the new surface (nullopt when nothing was in reach).
  std::optional<double> residual;
  double normal_angle_deg = 0;  ///< between old and new normal, when a place was found
  Vec3d from;                   ///< the mapped old position (new world)
  Vec3d to;                     ///< where it is now (== from when flagged)
  bool flagged() const { return outcome != TransferOutcome::moved; }
};

struct TransferReport {
  std::vector<TransferredPoint> points;
  std::size_t transferred = 0;     ///< points moved onto the new mesh
  std::size_t flagged = 0;         ///< points left in place, unbound
  std::size_t straight_joins = 0;  ///< curve joins that could not be walked on the new mesh
  std::size_t rebuilt_paths = 0;   ///< stroke pieces rebuilt from their sample hits
  std::size_t dropped_paths = 0;   ///< stroke pieces left with an empty path
  double median_residual = 0;      ///< over the moved points (0 when none)
  double max_residual = 0;
  double max_distance = 0;  ///< the limit used

  /// "transferred N, flagged F, residual median R1 max R2" (%.6g numbers).
  std::string summary_line() const;
};

/// Moves the annotations bound to mesh `surface` of the document onto mesh `to_surface` of
/// `target_scene` (the new mesh placed in its world), as described above. `source_scene`, when
/// given, holds the old mesh as surface `surface` (the document's scene): the old normals are
/// then its triangles' winding normals; without it, the recorded normals are used and their
/// sign ignored. Throws std::invalid_argument when `surface` is not a mesh of the document,
/// `to_surface` not a mesh of the target scene, or the transform is singular; the document is
/// then unchanged.
TransferReport transfer_document(Document& document, int surface, const Scene* source_scene,
                                 const Scene& target_scene, int to_surface,
                                 const TransferOptions& options = {});

}  // namespace sketch
