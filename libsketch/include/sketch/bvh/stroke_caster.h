// SPDX-License-Identifier: BSD-3-Clause
// Casting the samples of a pen stroke. Consecutive samples come from one eye and land close
// together. One sample at a time (as the pen moves), each ray first tests the leaf where the
// previous one hit, and a hit there bounds the search. A whole stroke at once (a replay, a
// refit) is traced in packets of consecutive samples, which share every node fetch and decode
// (MeshBvh::closest_hits_coherent): on the bench's strokes over the dragon that is about twice
// as fast as one sample at a time (docs/performance.md). Either way the answers are
// exactly MeshBvh::closest_hit's.
#pragma once

#include <cstdint>
#include <optional>
#include <span>

#include "sketch/bvh/mesh_bvh.h"

namespace sketch {

class StrokeCaster {
 public:
  /// `bvh` must outlive the caster.
  explicit StrokeCaster(const MeshBvh& bvh) : bvh_(&bvh) {}

  /// bvh.closest_hit(ray), starting from the previous hit.
  std::optional<MeshHit> cast(const Ray& ray) { return bvh_->closest_hit(ray, hint_); }
  /// cast() of each ray, in order (out.size() >= rays.size()), traced in packets.
  void cast(std::span<const Ray> rays, std::span<std::optional<MeshHit>> out) const {
    bvh_->closest_hits_coherent(rays, out);
  }
  /// Forgets the previous hit (a new stroke far from the last one; never needed for
  /// correctness).
  void reset() { hint_ = 0; }

 private:
  const MeshBvh* bvh_;
  std::uint32_t hint_ = 0;
};

}  // namespace sketch
