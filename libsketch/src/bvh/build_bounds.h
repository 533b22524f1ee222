// SPDX-License-Identifier: BSD-3-Clause
// Internal: what the BVH builders know about a range of primitive references, its box and the
// box of its centres, accumulated with SSE; and the partition that produces both sides' bounds
// in the same pass over memory, so a node's children need no bounds pass of their own.
#pragma once

#include <immintrin.h>

#include <cstdint>
#include <limits>
#include <utility>

#include "prim_ref.h"

namespace sketch::detail {

struct Bounds {
  BBox box, centroids;
  void grow(const Bounds& o) {
    box.grow(o.box);
    centroids.grow(o.centroids);
  }
};

/// Bounds of references added one by one, in registers. Each load takes four floats of the
/// PrimRef (box.lower, box.upper, center: each followed by a float the result ignores), all
/// inside it.
class BoundsAccumulator {
 public:
  void add(const PrimRef& r) {
    lower_ = _mm_min_ps(lower_, _mm_loadu_ps(&r.box.lower.x));
    upper_ = _mm_max_ps(upper_, _mm_loadu_ps(&r.box.upper.x));
    const __m128 c = _mm_loadu_ps(&r.center.x);
    center_lower_ = _mm_min_ps(center_lower_, c);
    center_upper_ = _mm_max_ps(center_upper_, c);
  }
  /// The box and centroid bounds of the references added (min and max are exact).
  Bounds bounds() const {
    Bounds b;
    b.box = box(lower_, upper_);
    b.centroids = box(center_lower_, center_upper_);
    return b;
  }

 private:
  static BBox box(__m128 lo, __m128 hi) {
    alignas(16) float l[4], h[4];
    _mm_store_ps(l, lo);
    _mm_store_ps(h, hi);
    return {{l[0], l[1], l[2]}, {h[0], h[1], h[2]}};
  }
  static __m128 inf() { return _mm_set1_ps(std::numeric_limits<float>::infinity()); }
  static __m128 minus_inf() { return _mm_set1_ps(-std::numeric_limits<float>::infinity()); }

  __m128 lower_ = inf(), upper_ = minus_inf();
  __m128 center_lower_ = inf(), center_upper_ = minus_inf();
};

/// Moves the references of [begin, end) for which `left_side` holds before the others (an
/// unstable partition, like std::partition) and accumulates each side's bounds. Returns the
/// first reference of the right side.
template <typename Pred>
std::uint32_t partition_refs(PrimRef* refs, std::uint32_t begin, std::uint32_t end,
                             Pred&& left_side, BoundsAccumulator& left, BoundsAccumulator& right) {
  PrimRef* l = refs + begin;
  PrimRef* r = refs + end;
  for (;;) {
    while (l < r && left_side(*l))
      left.add(*l++);
    while (l < r && !left_side(r[-1]))
      right.add(*--r);
    if (l >= r) break;
    // *l belongs right and r[-1] left: swap them into place.
    --r;
    std::swap(*l, *r);
    left.add(*l++);
    right.add(*r);
  }
  return static_cast<std::uint32_t>(l - refs);
}

}  // namespace sketch::detail
