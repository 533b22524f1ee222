// A triangle mesh with its BVH: closest-hit and any-hit ray queries.
#pragma once

#include <cstdint>
#include <optional>

#include "sketch/bvh.h"
#include "sketch/bvh_builder.h"
#include "sketch/mesh.h"
#include "sketch/ray.h"

namespace sketch {

/// A hit on a mesh: triangle id in mesh order and barycentrics per the DESIGN.md contract.
struct MeshHit {
  float t;
  std::uint32_t triangle;
  float b1;
  float b2;
};

enum class BvhBuilder { sah, median };

struct MeshBvhOptions {
  BvhBuilder builder = BvhBuilder::sah;
  SahConfig sah{};
  MedianConfig median{};
};

class MeshBvh {
 public:
  using Options = MeshBvhOptions;

  /// Builds over the usable triangles of `mesh` (see triangle_usable). The mesh must outlive
  /// this object and must not change while it is used.
  explicit MeshBvh(const TriangleMesh& mesh, const Options& options = {});

  /// Closest hit with t in (ray.t_min, ray.t_max).
  std::optional<MeshHit> closest_hit(const Ray& ray) const;
  /// True if anything is hit with t in (ray.t_min, ray.t_max).
  bool any_hit(const Ray& ray) const;

  const Bvh& bvh() const { return bvh_; }
  const TriangleMesh& mesh() const { return *mesh_; }
  BvhStats stats() const;

 private:
  const TriangleMesh* mesh_;
  Options options_;
  Bvh bvh_;
};

/// Closest hit by testing every triangle: the ground truth the BVH is checked against.
std::optional<MeshHit> closest_hit_brute_force(const TriangleMesh& mesh, const Ray& ray);

}  // namespace sketch
