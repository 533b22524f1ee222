// SPDX-License-Identifier: GPL-3.0-or-later
// The rays that `sketch3d-cli bench`, the micro-benchmarks and the CGAL validation cast, made in
// one place with fixed seeds so that every run and every engine sees the same ones:
//   stroke: strokes of 1000 samples, each from one eye through a smooth screen curve that stays
//           over the mesh (a steered random walk of ~1.5 px steps, as a pen moves);
//   mixed:  half 64x64 camera grids over the mesh, half random rays;
//   random: origins on a sphere of twice the bounding radius towards uniform points of the box;
//   edge:   rays aimed at points of edges shared by two triangles (two generators, see below);
//   vertex: rays aimed exactly at vertices used by two or more triangles.
// Depends on libsketch only (no Qt, VTK or CGAL).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "ray_sets/shared_edges.h"
#include "sketch/bvh/mesh_bvh.h"
#include "sketch/camera/camera.h"
#include "sketch/geometry/ray.h"
#include "sketch/mesh/mesh.h"

namespace sketch::rays {

enum class RayKind { stroke, mixed, random, edge, vertex };
const char* ray_kind_name(RayKind kind);
std::optional<RayKind> parse_ray_kind(std::string_view name);

/// The seeds the benchmark uses when none is given.
inline constexpr std::uint64_t kDefaultSeed = 20240901;
inline constexpr std::uint64_t kDefaultEdgeSeed = 77;

/// Samples per stroke.
inline constexpr std::size_t kStrokeSamples = 1000;

/// A pen stroke: display points of one camera; its ray i is CameraRays(camera).ray(points[i]).
struct ScreenStroke {
  Camera camera;
  std::vector<std::array<double, 2>> points;
};

/// Appends the stroke's rays, CameraRays(camera).ray(point).to_float() for each point, to `out`.
void append_rays(const ScreenStroke& stroke, std::vector<Ray>& out);

struct RaySet {
  RayKind kind = RayKind::random;
  std::vector<Ray> rays;
  /// Stroke rays only: the strokes the rays came from, in order.
  std::vector<ScreenStroke> strokes;
  /// Edge and vertex rays: the point each ray is aimed at (on the edge, or the vertex).
  std::vector<Vec3d> targets;
  /// Edge rays only, per ray: the two triangles of the aimed edge, its vertices (a, b), and
  /// how many usable triangles contain it (2: manifold).
  std::vector<std::array<std::uint32_t, 2>> neighbours;
  std::vector<std::array<std::uint32_t, 2>> edge_vertices;
  std::vector<std::uint32_t> edge_uses;
  /// Vertex rays only: the aimed vertex, per ray.
  std::vector<std::uint32_t> target_vertex;
  /// edge_rays and vertex_rays: how many pass exactly through their target (origin + direction
  /// is the target with no rounding); the others pass within rounding of it. facing_edge_rays
  /// are not aimed that way (0): their targets are in double, the rays within rounding of them.
  std::size_t exact_through = 0;
};

/// `count` random rays: directions of unit length.
RaySet random_rays(const TriangleMesh& mesh, std::size_t count, std::uint64_t seed = kDefaultSeed);

/// `count` rays, the first half from 64x64 grids of random cameras, the rest random rays.
RaySet mixed_rays(const TriangleMesh& mesh, std::size_t count, std::uint64_t seed = kDefaultSeed);

/// Stroke rays, `count` rounded up to whole strokes. Each stroke's camera looks at the mesh from
/// a random side (perspective, 30 degrees, 1600x1200 px, its view just containing the bounding
/// sphere); `bvh` (of the mesh) keeps the curve over the mesh.
RaySet stroke_rays(const MeshBvh& bvh, std::size_t count, std::uint64_t seed = kDefaultSeed);
RaySet stroke_rays(const TriangleMesh& mesh, std::size_t count, std::uint64_t seed = kDefaultSeed);

/// The benchmark's edge rays: aimed at points of interior edges (two triangles, both usable)
/// from outside, along the two triangles' mean normal tilted at random, kept only when both
/// triangles face the ray and it meets one of them (checked in double, where the float inputs
/// are exact): a miss there is a false miss. Fewer than `count` when the mesh has few such edges.
RaySet facing_edge_rays(const TriangleMesh& mesh, std::size_t count,
                        std::uint64_t seed = kDefaultEdgeSeed);

/// The validation's edge rays: aimed at a + s (b - a) computed in float as the mesh stores it
/// (s random or exactly 1/2) on edges drawn from `edges`, from either side: half the origins on
/// the sphere of 1.5 times the bounding radius, half off the surface within a cone around the
/// edge's normal or its opposite. Direction = target - origin in float; the origin is nudged,
/// when that makes the subtraction exact, so that the ray meets the target exactly.
RaySet edge_rays(const TriangleMesh& mesh, const std::vector<SharedEdge>& edges, std::size_t count,
                 std::uint64_t seed);

/// As edge_rays, aimed at vertices used by at least two usable triangles.
RaySet vertex_rays(const TriangleMesh& mesh, std::size_t count, std::uint64_t seed);

/// The set of one kind with the benchmark's generator: edge is facing_edge_rays.
RaySet make_ray_set(RayKind kind, const TriangleMesh& mesh, std::size_t count,
                    std::uint64_t seed = kDefaultSeed);

/// A ray as C++ hex-float source, for reproducers.
std::string hex(const Ray& ray);

}  // namespace sketch::rays
