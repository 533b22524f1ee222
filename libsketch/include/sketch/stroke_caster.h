// Casting the samples of a pen stroke. Consecutive samples come from one eye and land close
// together: a whole stroke is traced in packets of eight rays (each node fetched once per
// packet), and a single sample first tests the leaf where the previous one hit, whose hit then
// bounds the search. The answers are exactly MeshBvh::closest_hit's.
#pragma once

#include <cstdint>
#include <optional>
#include <span>

#include "sketch/mesh_bvh.h"

namespace sketch {

class StrokeCaster {
 public:
  /// `bvh` must outlive the caster.
  explicit StrokeCaster(const MeshBvh& bvh) : bvh_(&bvh) {}

  /// bvh.closest_hit(ray), starting from the previous hit.
  std::optional<MeshHit> cast(const Ray& ray) { return bvh_->closest_hit(ray, hint_); }
  /// bvh.closest_hit of each ray, in order: a stroke's samples, traced as packets.
  void cast(std::span<const Ray> rays, std::span<std::optional<MeshHit>> out) const {
    bvh_->closest_hits(rays, out);
  }
  /// Forgets the previous hit (a new stroke far from the last one; never needed for
  /// correctness).
  void reset() { hint_ = 0; }

 private:
  const MeshBvh* bvh_;
  std::uint64_t hint_ = 0;
};

}  // namespace sketch
