// SPDX-License-Identifier: GPL-3.0-or-later
// Casting a ray set through sketch's BVH and through the CGAL reference, deciding every
// disagreement with exact predicates, and the figures the tests print and assert on.
//
// The rules:
// * The reference is the set of usable triangles (sketch::triangle_usable). A degenerate
//   (zero-area) triangle is never hit by sketch by design, so it is not in the reference: a ray
//   whose only exact hit would be one counts as a miss.
// * Hit or miss is decided by CGAL's exact do_intersect(Ray_3, Triangle_3) over the usable
//   triangles (EPICK). The float watertight test answers exactly for vertices moved by a few
//   ulps relative to the ray; delta = rounding_delta(distance) bounds that movement.
// * Sketch misses, the ray exactly hits: if one of 32 translations of the ray by delta (16
//   perpendicular to it, 16 in the plane of the nearest triangle it meets) misses, the ray grazes
//   the surface within rounding (a silhouette, an open rim, a ray in the plane of a triangle):
//   counted as grazing. Otherwise, if the nearest exact contacts are all on edges or vertices and
//   share no vertex (a T-junction: a vertex of some triangles lies on an edge of another, as
//   where skipped degenerate triangles leave a gap of zero width): counted as t-junction, because
//   watertightness is a property of shared edges and vertices. Anything else is a false miss.
// * Sketch hits: its triangle at its barycentrics must lie within rounding_delta((distance +
//   triangle size) shallow_factor(cos)) of the ray (float barycentrics are good to a few ulps of
//   that, see below), or it is a wrong triangle. If the ray exactly misses everything, a hit that
//   near the ray is grazing, any other a false hit.
// * Both hit: t is compared with CGAL's. Float t is good to a few ulps of the larger of the hit
//   distance and the triangle's size (vertices are taken relative to the ray origin), divided by
//   the cosine between the ray and the triangle's normal when the ray is within 3 degrees of the
//   triangle's plane (the error grows as eps/|cos| there). So the error |t - t_cgal| |d| must be
//   at most 1e-5 max(t |d|, triangle size) shallow_factor(cos); where the hit is farther than
//   the triangle's size and the ray is 3 degrees or more off its plane, that is exactly
//   |t - t_cgal| <= 1e-5 t, and that figure (dt/t) is reported and asserted on its own.
//   Same triangle: an error beyond this is a t error. Different triangles within it: a tie (the
//   same point on a shared edge or vertex, or on overlapping triangles). Different depths: if
//   CGAL's is nearer, exactly on its triangle, and the ray and all its translations meet a
//   surface before the middle of the two depths, sketch missed a nearer hit (an error); if only
//   some do, nearer-grazing. If sketch's is nearer and exactly on its triangle, CGAL is wrong
//   (counted, not an error); if only within rounding, nearer-grazing.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "exact_reference.h"
#include "ray_sets/ray_set.h"
#include "sketch/bvh/mesh_bvh.h"

namespace sketch::validation {

using rays::RayKind;
using rays::RaySet;

inline constexpr double kTTolerance = 1e-5;
/// Below this |cos| between ray and triangle normal (3 degrees off the plane), a hit is shallow.
inline constexpr double kShallowCos = 0.05;
/// How much float error grows for a hit at incidence |cos|: 1 unless shallow, then 0.05/|cos|.
double shallow_factor(double cos);

struct Figures {
  std::string mesh;
  std::string builder;
  RayKind kind = RayKind::random;
  std::size_t rays = 0;
  std::size_t exact_through = 0;
  std::size_t sketch_hits = 0;
  std::size_t exact_hits = 0;
  std::size_t false_misses = 0;    ///< sketch misses, the ray really hits
  std::size_t false_hits = 0;      ///< sketch hits, the ray really misses
  std::size_t grazing = 0;         ///< hit/miss disagreements within rounding
  std::size_t tjunction = 0;       ///< misses at a non-shared contact (see above)
  std::size_t wrong_triangle = 0;  ///< sketch's hit point is not near the ray
  std::size_t nearer_missed = 0;   ///< sketch's hit is behind a robust hit CGAL found
  std::size_t nearer_grazing = 0;  ///< depths differ, the nearer hit is only met within rounding
  std::size_t ties = 0;            ///< different triangles at the same depth
  std::size_t t_errors = 0;        ///< same triangle, t error beyond the tolerance
  std::size_t cgal_wrong = 0;      ///< CGAL's first_intersection contradicts the exact answer
  /// Edge and vertex rays: how many cross the surface at their target (crossing_at_target), and
  /// how many of those disagree with the exact answer (any of the four kinds above).
  std::size_t crossing = 0;
  std::size_t crossing_disagreements = 0;
  double max_rel_dt = 0;      ///< |dt|/t, same triangle, well conditioned (see above)
  double max_rel_dt_all = 0;  ///< |dt|/t, same triangle, all hits
  double sketch_ms = 0;
  double cgal_ms = 0;
  std::vector<std::string> reproducers;  ///< the first few errors, as hex-float rays

  std::size_t disagreements() const { return false_misses + false_hits + grazing + tjunction; }
  double agreement_percent() const {
    return rays == 0 ? 100.0 : 100.0 * double(rays - disagreements()) / double(rays);
  }
  Figures& operator+=(const Figures& o);
};

/// Per ray of an edge or vertex set (all false for other kinds): does the ray cross the surface
/// at its target, so that every ray within rounding of it meets the surface there too? Decided
/// with exact orientations:
/// * an edge ray: exactly two usable triangles contain the edge, and their third vertices lie
///   strictly on opposite sides of the plane through the ray origin and the edge;
/// * a vertex ray: the usable triangles around the vertex close up (each of their edges at the
///   vertex is in exactly two of them), and the origin sees every one of them strictly from the
///   same side; their projections from the origin then wind around the vertex and cover a
///   neighbourhood of it.
/// The other aimed rays only touch the surface at their target (a silhouette, a rim, a fold, a
/// non-manifold or inconsistently wound feature): whether they meet it is decided by rounding.
std::vector<bool> crossing_at_target(const TriangleMesh& mesh, const RaySet& set);

/// Any closest-hit engine over `mesh`: sketch's BVH, or a deliberately leaky one to show that
/// the rules catch it.
using ClosestHit = std::function<std::optional<MeshHit>(const Ray&)>;

Figures compare(const std::string& mesh_name, const std::string& engine, const TriangleMesh& mesh,
                const ClosestHit& closest_hit, const ExactReference& ref, const RaySet& set);
/// compare() with bvh.closest_hit.
Figures compare(const std::string& mesh_name, const std::string& builder, const MeshBvh& bvh,
                const ExactReference& ref, const RaySet& set);

void print_figures_header();
void print_figures(const Figures& f);

/// BVH closest hit against closest_hit_brute_force on the first `count` rays of the set, and
/// the hinted closest_hit (the hint chained from ray to ray, as along a stroke) and the packets
/// of closest_hits_coherent against the plain one on all of them (a mismatch of either counts
/// in hinted_mismatches). All promise the same answer bit for bit: the smallest t, and of equal
/// t the lowest triangle id, whatever the order of the tests.
struct BruteForceFigures {
  std::size_t rays = 0;
  std::size_t hits = 0;
  std::size_t mismatches = 0;  ///< hit/miss, t, triangle or barycentrics differ
  std::size_t hinted_rays = 0;
  std::size_t hinted_mismatches = 0;
  double ms = 0;  ///< brute-force part
  std::vector<std::string> reproducers;
};
BruteForceFigures compare_brute_force(const MeshBvh& bvh, const RaySet& set, std::size_t count);

/// Cramer's rule against the watertight test on the two neighbours of each aimed edge, over the
/// rays that exactly meet one of the two and cross the edge (the neighbours lie strictly on both
/// sides of the plane through the origin and the edge).
struct LeakFigures {
  std::size_t crossing_rays = 0;
  std::size_t cramer_leaks = 0;      ///< both neighbours missed by intersect_cramer
  std::size_t watertight_leaks = 0;  ///< both neighbours missed by intersect_watertight
  std::vector<std::string> reproducers;
};
LeakFigures count_leaks(const TriangleMesh& mesh, const ExactReference& ref, const RaySet& edges);

}  // namespace sketch::validation
