// The benchmark's rays, made with fixed seeds so every run and every engine sees the same ones.
//   stroke: strokes of 1000 samples, each from one eye through a smooth screen curve that stays
//           over the mesh (a steered random walk of ~1.5 px steps, as a pen moves);
//   mixed:  half camera grids over the mesh, half random rays;
//   random: origins on a sphere around the mesh towards random points in its box;
//   edge:   rays aimed at points of interior edges whose two triangles both face the ray, so
//           that exact arithmetic says they hit: a miss there is a false miss.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "sketch/camera/camera.h"
#include "sketch/mesh/mesh.h"
#include "sketch/geometry/ray.h"

namespace sketch::bench {

enum class RayKind { stroke, mixed, random };
RayKind parse_ray_kind(const std::string& name);  ///< throws std::invalid_argument
const char* ray_kind_name(RayKind kind);

/// A pen stroke: display points of one camera; ray i is camera.ray(points[i]).
struct Stroke {
  Camera camera;
  std::vector<std::array<double, 2>> points;
};

struct RaySet {
  std::vector<Ray> rays;
  std::vector<Stroke> strokes;  ///< stroke kind only: the strokes the rays came from, in order
};

inline constexpr std::size_t kStrokeSamples = 1000;

/// `count` rays (stroke: rounded up to whole strokes).
RaySet make_ray_set(RayKind kind, const TriangleMesh& mesh, std::size_t count,
                    std::uint64_t seed = 20240901);

/// Rays through interior edges (see above); fewer than `count` when the mesh has few such edges.
std::vector<Ray> make_edge_rays(const TriangleMesh& mesh, std::size_t count,
                                std::uint64_t seed = 77);

}  // namespace sketch::bench
