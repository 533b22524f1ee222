// SPDX-License-Identifier: BSD-3-Clause
// Internal: one ray against the eight child boxes of a WideNode, and the closest-hit and any-hit
// traversals of a WideBvh. AVX when the library is compiled for it (SKETCH_SIMD=avx2), two SSE
// halves otherwise; both decode the quantized planes exactly as WideNode::plane does and then
// compute the same conservative slab test as slab_test() in bbox.h on the decoded boxes.
#pragma once

#include <immintrin.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>

#include "float8.h"
#include "sketch/bvh/wide_bvh.h"
#include "sketch/geometry/bbox.h"
#include "sketch/geometry/ray.h"

namespace sketch::detail {

/// A ray prepared for wide box tests: origin, inverse direction (and grown for the far plane),
/// and which plane row is the near / far plane on each axis, as byte offsets into WideNode::q.
struct WideRay {
  WideRay() = default;
  float origin[3];
  float inv[3];
  float inv_far[3];
  std::uint32_t near_row[3];  ///< byte offset of the near plane's row in WideNode::q
  std::uint32_t far_row[3];
  explicit WideRay(const Ray& ray) {
    constexpr std::uint32_t row_bytes = kWideArity;
    for (int a = 0; a < 3; ++a) {
      origin[a] = ray.origin[a];
      inv[a] = 1.0f / ray.direction[a];
      inv_far[a] = inv[a] * kSlabFarGrowth;
      const bool negative = std::signbit(ray.direction[a]);
      near_row[a] = row_bytes * static_cast<std::uint32_t>(negative ? 3 + a : a);
      far_row[a] = row_bytes * static_cast<std::uint32_t>(negative ? a : 3 + a);
    }
  }
};

// The entry and exit distances are reduced as max(max(x, y), max(z, t_min)) (and likewise
// min): two dependent steps instead of three, which matters because a traversal is one long
// chain of dependent node tests. max/min return their second operand when either is NaN
// (0 * inf on a slab the ray runs along, exactly on its plane), so a NaN slab drops at most its
// own pair's contribution: the test can only keep more boxes than slab_test, never fewer, and
// the closest hit does not depend on which extra boxes are visited.

/// Child s's plane in WideNode::q's row at byte offset `off` (axis `a`), decoded as
/// WideNode::plane for all eight slots.
inline Float8 decode_row(const WideNode& node, std::uint32_t off, int a) {
  const Float8 q = Float8::from_bytes(&node.q[0][0] + off);
  return Float8::set1(node.origin[a]) +
         q * Float8::set1_bits(WideNode::spacing_bits(node.exponent[a]));
}

/// The slab test on eight boxes given the distances to their near and far planes on each axis:
/// the entry distances into `t_near`, and all-ones lanes for the boxes entered within
/// [t_min, t_max].
inline Float8 slab_entered(const Float8 (&near)[3], const Float8 (&far)[3], float t_min,
                           float t_max, Float8& t_near) {
  t_near = max(max(near[0], near[1]), max(near[2], Float8::set1(t_min)));
  const Float8 tf = min(min(far[0], far[1]), min(far[2], Float8::set1(t_max)));
  return t_near <= tf;
}

/// Bit s set when the ray enters child s's box with t in [t_min, t_max]; t_near[s] is where.
inline unsigned intersect_children(const WideNode& node, const WideRay& r, float t_min, float t_max,
                                   float* t_near) {
  Float8 near[3], far[3];
  for (int a = 0; a < 3; ++a) {
    const Float8 o = Float8::set1(r.origin[a]);
    near[a] = (decode_row(node, r.near_row[a], a) - o) * Float8::set1(r.inv[a]);
    far[a] = (decode_row(node, r.far_row[a], a) - o) * Float8::set1(r.inv_far[a]);
  }
  Float8 tn;
  const unsigned mask = slab_entered(near, far, t_min, t_max, tn).mask();
  tn.store(t_near);
  return mask & node.valid;
}

/// Relative slack on the pruning bound: boxes and triangles are pruned only beyond
/// best_t * (1 + kPruneSlack), so a triangle whose computed t ties with (or rounds just below)
/// the best is never skipped because of rounding. Results then depend on the set of hits alone,
/// not on the visiting order (see WideTraversal::closest).
inline constexpr float kPruneSlack = 1.0f / 65536.0f;
/// The slack is at least the smallest normal float, so that a tie at t = 0 (a ray with a negative
/// t_min that starts on a shared edge) is kept too: relative slack alone gives a bound of 0 there,
/// and the triangle found second, even with the lower id, would fail t < bound.
inline constexpr float kPruneSlackFloor = std::numeric_limits<float>::min();

inline float prune_bound(float best_t, float ray_t_max) {
  const float relative = (best_t < 0 ? -best_t : best_t) * kPruneSlack;
  const float b = best_t + (relative > kPruneSlackFloor ? relative : kPruneSlackFloor);
  return b < ray_t_max ? b : ray_t_max;
}

/// Starts loading a pushed child's node (both its cache lines) while the nearer one is visited.
inline void prefetch(const WideBvh& bvh, std::uint32_t ref) {
  if (wide_is_leaf(ref)) return;
  const char* p = reinterpret_cast<const char*>(bvh.nodes.data() + ref);
  _mm_prefetch(p, _MM_HINT_T0);
  _mm_prefetch(p + sizeof(WideNode) - 1, _MM_HINT_T0);
}

/// A key that orders children by entry distance (any float, by its bits made monotonic), with the
/// slot in the low bits.
inline std::uint64_t sort_key(float t, int slot) {
  std::uint32_t bits;
  __builtin_memcpy(&bits, &t, sizeof bits);
  bits ^= (bits >> 31) != 0 ? 0xffffffffu : 0x80000000u;
  return std::uint64_t(bits) << 32 | static_cast<std::uint32_t>(slot);
}

/// One ray's closest-hit traversal, near child first, as a state that advances one node or leaf
/// per step(): a single ray runs its steps back to back (traverse_wide_closest), a stream of
/// rays interleaves the steps of several (traverse_wide_closest_stream), so that the chain of
/// dependent loads and box tests of one ray overlaps the others'.
class ClosestWalk {
 public:
  ClosestWalk() = default;
  /// `bound`: the pruning bound to start with (ray.t_max, or less after a hint); `skip`: a
  /// leaf reference already tested by the caller (0: none).
  ClosestWalk(const Ray& ray, float bound, std::uint32_t skip) { reset(ray, bound, skip); }

  /// Starts over at the root for `ray`.
  void reset(const Ray& ray, float bound, std::uint32_t skip) {
    r_ = WideRay(ray);
    t_min_ = ray.t_min;
    bound_ = bound;
    skip_ = skip;
    ref_ = 0;
    have_ref_ = true;
    top_ = 0;
  }

  /// Visits the next node or leaf; `leaf(ref, bound)` tests a leaf and returns the new pruning
  /// bound. After a node, the child to visit next is prefetched (`prefetch_leaf(ref)` for a
  /// leaf), which measured faster even for one ray. False when the traversal is over.
  template <typename LeafFn, typename PrefetchLeafFn>
  bool step(const WideBvh& bvh, LeafFn&& leaf, PrefetchLeafFn&& prefetch_leaf) {
    if (!have_ref_) {
      do {
        if (top_ == 0) return false;
        --top_;
      } while (stack_[top_].t > bound_);
      ref_ = stack_[top_].ref;
      have_ref_ = true;
    }
    if (wide_is_leaf(ref_)) {
      if (ref_ != skip_) bound_ = leaf(ref_, bound_);
      have_ref_ = false;
      return true;
    }
    const WideNode& node = bvh.nodes[ref_];
    alignas(32) float tn[kWideArity];
    const unsigned mask = intersect_children(node, r_, t_min_, bound_, tn);
    if (mask == 0) {
      have_ref_ = false;
      return true;
    }
    ref_ = nearest_pushing_others(bvh, node, mask, tn);
    if (wide_is_leaf(ref_))
      prefetch_leaf(ref_);
    else
      prefetch(bvh, ref_);
    return true;
  }

 private:
  struct Entry {
    std::uint32_t ref;
    float t;
  };

  /// The nearest of the entered children (`mask`, entry distances `tn`); the others are pushed
  /// far to near, so they pop nearest first.
  std::uint32_t nearest_pushing_others(const WideBvh& bvh, const WideNode& node, unsigned mask,
                                       const float* tn) {
    int s = __builtin_ctz(mask);
    mask &= mask - 1;
    if (mask == 0) return node.child[s];  // one child: go straight on
    const int s2 = __builtin_ctz(mask);
    mask &= mask - 1;
    if (mask == 0) {  // two (the common case): push the farther, go to the nearer
      const bool second_nearer = tn[s2] < tn[s];
      const int near_slot = second_nearer ? s2 : s, far_slot = second_nearer ? s : s2;
      push(bvh, node.child[far_slot], tn[far_slot]);
      return node.child[near_slot];
    }
    // More: sort (entry distance, slot) keys in descending order, push all but the nearest.
    std::uint64_t keys[kWideArity];
    int n = 0;
    keys[n++] = sort_key(tn[s], s);
    keys[n++] = sort_key(tn[s2], s2);
    while (mask) {
      s = __builtin_ctz(mask);
      mask &= mask - 1;
      keys[n++] = sort_key(tn[s], s);
    }
    for (int i = 1; i < n; ++i) {
      const std::uint64_t k = keys[i];
      int j = i;
      for (; j > 0 && keys[j - 1] < k; --j)
        keys[j] = keys[j - 1];
      keys[j] = k;
    }
    for (int i = 0; i < n - 1; ++i) {
      const int slot = static_cast<int>(keys[i] & (kWideArity - 1));
      push(bvh, node.child[slot], tn[slot]);
    }
    return node.child[keys[n - 1] & (kWideArity - 1)];
  }
  void push(const WideBvh& bvh, std::uint32_t ref, float t) {
    stack_[top_++] = {ref, t};
    prefetch(bvh, ref);
  }

  WideRay r_;
  float t_min_ = 0;
  float bound_ = 0;
  std::uint32_t skip_ = 0;
  std::uint32_t ref_ = 0;  // the node or leaf to visit next, when have_ref_
  bool have_ref_ = true;   // starts at the root, nodes[0]
  int top_ = 0;
  // The builders bound the binary tree's depth (bvh_builder.cpp), and a wide node pushes at
  // most seven children per level.
  Entry stack_[8 * 64];
};

/// Closest-hit traversal of one ray (see ClosestWalk for the arguments).
template <typename LeafFn, typename PrefetchLeafFn>
void traverse_wide_closest(const WideBvh& bvh, const Ray& ray, float bound, std::uint32_t skip,
                           LeafFn&& leaf, PrefetchLeafFn&& prefetch_leaf) {
  if (bvh.nodes.empty()) return;
  ClosestWalk walk(ray, bound, skip);
  while (walk.step(bvh, leaf, prefetch_leaf)) {
  }
}

/// Rays traced kStreamWidth at a time with their steps interleaved. Slot k takes the k-th
/// of kStreamWidth equal runs of the rays, in order: coherent rays (a stroke's samples) stay
/// coherent within a slot, while the slots are far enough apart that their cache misses overlap
/// instead of waiting on the same lines. `start(slot, i)` prepares ray i in `slot` and returns it;
/// `leaf(slot, ref, bound)` tests a leaf for the ray in `slot`; `finish(slot, i)` is called when
/// ray i's traversal is over; `prefetch_leaf(ref)` starts loading a leaf's data. Each step
/// prefetches what the slot visits next, so the load is under way while the other slots take their
/// steps. Each answer is the single-ray traversal's.
inline constexpr int kStreamWidth = 8;

template <typename StartFn, typename LeafFn, typename PrefetchLeafFn, typename FinishFn>
void traverse_wide_closest_stream(const WideBvh& bvh, std::size_t count, StartFn&& start,
                                  LeafFn&& leaf, PrefetchLeafFn&& prefetch_leaf,
                                  FinishFn&& finish) {
  if (bvh.nodes.empty()) {
    for (std::size_t i = 0; i < count; ++i) {
      start(0, i);
      finish(0, i);
    }
    return;
  }
  ClosestWalk walks[kStreamWidth];
  std::size_t next[kStreamWidth], end[kStreamWidth];
  unsigned active = 0;
  for (int k = 0; k < kStreamWidth; ++k) {
    next[k] = count * k / kStreamWidth;
    end[k] = count * (k + 1) / kStreamWidth;
    if (next[k] == end[k]) continue;
    const Ray& ray = start(k, next[k]);
    walks[k].reset(ray, ray.t_max, 0);
    active |= 1u << k;
  }
  while (active) {
    for (unsigned m = active; m; m &= m - 1) {
      const int k = __builtin_ctz(m);
      if (walks[k].step(
              bvh, [&](std::uint32_t ref, float b) { return leaf(k, ref, b); }, prefetch_leaf))
        continue;
      finish(k, next[k]);
      if (++next[k] < end[k]) {
        const Ray& ray = start(k, next[k]);
        walks[k].reset(ray, ray.t_max, 0);
      } else {
        active &= ~(1u << k);
      }
    }
  }
}

/// Any-hit traversal: stops when `leaf(ref)` returns true.
template <typename LeafFn>
bool traverse_wide_any(const WideBvh& bvh, const Ray& ray, LeafFn&& leaf) {
  if (bvh.nodes.empty()) return false;
  const WideRay r(ray);
  std::uint32_t stack[8 * 64];
  int top = 0;
  stack[top++] = 0;
  alignas(32) float tn[kWideArity];
  while (top > 0) {
    const std::uint32_t ref = stack[--top];
    if (wide_is_leaf(ref)) {
      if (leaf(ref)) return true;
      continue;
    }
    const WideNode& node = bvh.nodes[ref];
    unsigned mask = intersect_children(node, r, ray.t_min, ray.t_max, tn);
    while (mask) {
      const int s = __builtin_ctz(mask);
      mask &= mask - 1;
      stack[top++] = node.child[s];
    }
  }
  return false;
}

}  // namespace sketch::detail
