// Casting the samples of a pen stroke. Consecutive samples come from one eye and land close
// together, so each ray first tests the leaf where the previous one hit, and a hit there bounds
// the search. The answers are exactly MeshBvh::closest_hit's. (MeshBvh::closest_hits, which
// interleaves eight rays, is faster on unrelated rays but was measured slower on a stroke's
// 1.5 px samples: see docs/performance.md.)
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
  /// cast() of each ray, in order (out.size() >= rays.size()).
  void cast(std::span<const Ray> rays, std::span<std::optional<MeshHit>> out) {
    for (std::size_t i = 0; i < rays.size(); ++i)
      out[i] = cast(rays[i]);
  }
  /// Forgets the previous hit (a new stroke far from the last one; never needed for
  /// correctness).
  void reset() { hint_ = 0; }

 private:
  const MeshBvh* bvh_;
  std::uint64_t hint_ = 0;
};

}  // namespace sketch
