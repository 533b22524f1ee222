// The rays the validation casts: random rays, stroke-like camera rays, and rays aimed exactly at
// shared edges and at vertices. Deterministic for a given seed.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "sketch/mesh/mesh.h"
#include "sketch/geometry/ray.h"

namespace sketch::validation {

enum class RayKind { random, stroke, edge, vertex };
const char* to_string(RayKind kind);

/// An edge shared by at least two usable triangles (the first two are kept).
struct SharedEdge {
  std::uint32_t a, b;              ///< vertex ids
  std::array<std::uint32_t, 2> t;  ///< two triangles that contain the edge
  std::uint32_t uses = 2;          ///< how many usable triangles contain it (2: manifold)
};
/// All edges shared by two or more usable triangles, in a deterministic order.
std::vector<SharedEdge> shared_edges(const TriangleMesh& mesh);

struct RaySet {
  RayKind kind = RayKind::random;
  std::vector<Ray> rays;
  /// Edge rays only: the two neighbours of the aimed edge, per ray.
  std::vector<std::array<std::uint32_t, 2>> neighbours;
  /// Edge rays only: the aimed edge's vertices (a, b), per ray.
  std::vector<std::array<std::uint32_t, 2>> edge_vertices;
  /// Edge rays only: how many usable triangles contain the aimed edge, per ray.
  std::vector<std::uint32_t> edge_uses;
  /// Vertex rays only: the aimed vertex, per ray.
  std::vector<std::uint32_t> target_vertex;
  /// Edge and vertex rays: how many pass exactly through their float target (o + 1 d = target
  /// with no rounding), the others pass within rounding of it.
  std::size_t exact_through = 0;
};

/// Origins on a sphere of twice the bounding radius, aimed at uniform points of the box grown
/// by 10%: a mix of hits and misses from every side.
RaySet random_rays(const TriangleMesh& mesh, std::size_t count, std::uint64_t seed);

/// Strokes as a person draws them: for each stroke a camera (sketch::Camera, perspective, 30
/// degrees) looks at the mesh from a random side, and a smooth curve over the viewport is sampled
/// densely; each sample gives Camera::ray(x, y) converted to float.
RaySet stroke_rays(const TriangleMesh& mesh, std::size_t count, std::uint64_t seed);

/// Rays aimed at a point of a shared edge, computed in float as the mesh stores it
/// (a + s (b - a), s random or exactly 1/2). Origin: half on the bounding sphere, half off the
/// surface within a cone around the edge's normal. Direction = target - origin in float; the
/// origin is nudged, when that makes the subtraction exact, so the ray meets the target exactly.
RaySet edge_rays(const TriangleMesh& mesh, const std::vector<SharedEdge>& edges, std::size_t count,
                 std::uint64_t seed);

/// Same as edge_rays with targets at vertices used by at least two usable triangles.
RaySet vertex_rays(const TriangleMesh& mesh, std::size_t count, std::uint64_t seed);

/// A ray as C++ hex-float source, for reproducers.
std::string hex(const Ray& ray);

}  // namespace sketch::validation
