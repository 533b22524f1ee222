// SPDX-License-Identifier: BSD-3-Clause
// Internal: closest-hit traversal of a packet of up to 32 rays that leave one origin with the
// same direction signs, such as consecutive samples of a pen stroke (every ray of a stroke leaves
// the eye).
//
// A node is fetched and decoded once for the whole packet, and because the rays share their
// origin, the decoded planes minus the origin are shared too: each ray then only scales them by
// its inverse direction and reduces them, the same operations in the same order as its
// single-ray test (intersect_children), so each ray enters exactly the boxes that test would
// enter with the same bound. Children are pushed with the set of rays that entered them and the
// nearest entry distance among those rays, and every pushed child is prefetched at once, so the
// cache misses of different rays of the packet overlap.
//
// Each ray keeps its own pruning bound. The packet visits nodes in its own order, so a ray's
// bound at a node may differ from its bound there in its single-ray traversal (it may test other
// leaves), but it is never below prune_bound of its final hit: the leaf holding its closest hit
// is reached, and since the closest hit is defined by (t, triangle id) alone, the answers are
// the single-ray answers.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <memory>
#include <span>

#include "float8.h"
#include "sketch/bvh/wide_bvh.h"
#include "sketch/geometry/ray.h"
#include "wide_traversal.h"

namespace sketch::detail {

/// Rays per packet. On the bench's strokes over the dragon, 16 measured about 8 % faster than 8,
/// and 32 another 8-10 % (docs/performance.md).
inline constexpr int kPacketSize = 32;
/// Rays per group: per-ray bounds are compared eight at a time.
inline constexpr int kGroup = 8;
inline constexpr int kGroups = kPacketSize / kGroup;
static_assert(kPacketSize % kGroup == 0 && kPacketSize <= 32, "rays are bits of an unsigned");

/// Rays in one packet are at most this far in angle from its first ray: about 2 degrees. A
/// stroke's samples 1.5 px apart on a 1600 px wide, 30 degree view span about 1.2 degrees over
/// 32 samples and stay one packet; the pixels of a coarse grid, 25 px apart, do not, and are
/// faster as lone rays (docs/performance.md).
inline constexpr float kPacketSpreadCos = 0.99939f;

/// Can rays a (a packet's first ray) and b share a packet: the same origin, bit for bit, the same
/// sign of the direction on every axis (so the same near and far planes), and directions within
/// the packet's spread?
inline bool same_packet(const Ray& a, const Ray& b) {
  // Bit for bit on purpose (0 and -0 differ): Vec3f is three floats with no padding.
  // NOLINTNEXTLINE(bugprone-suspicious-memory-comparison)
  if (std::memcmp(&a.origin, &b.origin, sizeof a.origin) != 0) return false;
  for (int k = 0; k < 3; ++k)
    if (std::signbit(a.direction[k]) != std::signbit(b.direction[k])) return false;
  const float along = dot(a.direction, b.direction);
  return along * along >= kPacketSpreadCos * kPacketSpreadCos * dot(a.direction, a.direction) *
                              dot(b.direction, b.direction);
}

/// One packet's closest-hit traversal as a state that advances one node or leaf per step(), so
/// that the steps of several packets can be interleaved (see ClosestWalk).
class PacketWalk {
 public:
  /// Starts at the root for rays[0..count) (1 <= count <= kPacketSize, all same_packet as
  /// rays[0]).
  void reset(const Ray* rays, int count) {
    for (int i = 0; i < count; ++i) {
      const WideRay r(rays[i]);
      for (int a = 0; a < 3; ++a) {
        inv_[a][i] = r.inv[a];
        inv_far_[a][i] = r.inv_far[a];
      }
      if (i == 0)  // the origin and the plane rows, shared by the packet
        for (int a = 0; a < 3; ++a) {
          origin_[a] = r.origin[a];
          near_row_[a] = static_cast<int>(r.near_row[a] / kWideArity);
          far_row_[a] = static_cast<int>(r.far_row[a] / kWideArity);
        }
      t_min_[i] = rays[i].t_min;
      bound_[i] = rays[i].t_max;
    }
    // Slots past `count` are in no entry's rays; their bounds are only compared, eight at a time.
    for (int i = count; i < kPacketSize; ++i)
      bound_[i] = -INFINITY;
    stack_[0] = {0, -INFINITY, count == 32 ? ~0u : (1u << count) - 1};
    top_ = 1;
  }

  /// Visits the next node or leaf: `leaf(i, ref, bound)` tests ray i against a leaf and returns
  /// its new bound; every child pushed is prefetched (`prefetch_leaf(ref)` for a leaf). False
  /// when the traversal is over.
  template <typename LeafFn, typename PrefetchLeafFn>
  bool step(const WideBvh& bvh, LeafFn&& leaf, PrefetchLeafFn&& prefetch_leaf) {
    if (top_ == 0) return false;
    const Entry e = stack_[--top_];
    // A ray whose bound is below the nearest entry distance cannot enter.
    unsigned below = 0;
    for (int g = 0; g < kGroups; ++g)
      below |= (Float8::load(bound_ + kGroup * g) < Float8::set1(e.t)).mask() << (kGroup * g);
    const unsigned active = e.rays & ~below;
    if (active == 0) return true;
    if (wide_is_leaf(e.ref)) {
      for (unsigned m = active; m; m &= m - 1) {
        const int i = __builtin_ctz(m);
        bound_[i] = leaf(i, e.ref, bound_[i]);
      }
      return true;
    }
    const WideNode& node = bvh.nodes[e.ref];
    Float8 plane[6];
    for (int row = 0; row < 6; ++row) {
      const int a = row % 3;
      plane[row] = decode_row(node, static_cast<std::uint32_t>(row * kWideArity), a) -
                   Float8::set1(origin_[a]);
    }
    // Lane s of `rays_in` collects the rays that enter child s, ray i as bit i: each ray ORs its
    // bit into the lanes of the children it enters, which takes two vector operations per ray
    // (an 8x8 bit transpose per group of eight rays did the same 6-8 % slower; see
    // docs/performance.md).
    Float8 rays_in = Float8::set1_bits(0);
    unsigned children = 0;  // bit s: some ray enters child s
    Float8 nearest = Float8::set1(INFINITY);
    for (unsigned m = active; m; m &= m - 1) {
      const int i = __builtin_ctz(m);
      Float8 near[3], far[3];
      for (int a = 0; a < 3; ++a) {
        near[a] = plane[near_row_[a]] * Float8::set1(inv_[a][i]);
        far[a] = plane[far_row_[a]] * Float8::set1(inv_far_[a][i]);
      }
      Float8 tn;
      const Float8 in = slab_entered(near, far, t_min_[i], bound_[i], tn);
      rays_in = rays_in | (in & Float8::set1_bits(1u << i));
      children |= in.mask();
      // Only the rays that enter a child count towards its nearest entry.
      nearest = min(nearest, Float8::select(in, tn, Float8::set1(INFINITY)));
    }
    children &= node.valid;
    if (children == 0) return true;
    push_children(bvh, node, children, rays_in, nearest, prefetch_leaf);
    return true;
  }

 private:
  struct Entry {
    std::uint32_t ref;
    float t;        // the nearest entry distance of the rays that entered
    unsigned rays;  // bit i: ray i entered
  };

  /// Pushes the entered children (bit s of `children`) far to near, so that the nearest pops
  /// first, and prefetches each.
  template <typename PrefetchLeafFn>
  void push_children(const WideBvh& bvh, const WideNode& node, unsigned children, Float8 rays_in,
                     Float8 nearest, PrefetchLeafFn&& prefetch_leaf) {
    alignas(32) float tn[kWideArity];
    nearest.store(tn);
    alignas(32) float rays_bits[kWideArity];
    rays_in.store(rays_bits);
    std::uint64_t keys[kWideArity];
    int n = 0;
    for (; children; children &= children - 1) {
      const int s = __builtin_ctz(children);
      keys[n++] = sort_key(tn[s], s);
    }
    for (int i = 1; i < n; ++i) {  // descending
      const std::uint64_t k = keys[i];
      int j = i;
      for (; j > 0 && keys[j - 1] < k; --j)
        keys[j] = keys[j - 1];
      keys[j] = k;
    }
    for (int i = 0; i < n; ++i) {
      const int s = static_cast<int>(keys[i] & (kWideArity - 1));
      const std::uint32_t ref = node.child[s];
      unsigned rays;
      std::memcpy(&rays, &rays_bits[s], sizeof rays);
      stack_[top_++] = {ref, tn[s], rays};
      if (wide_is_leaf(ref))
        prefetch_leaf(ref);
      else
        prefetch(bvh, ref);
    }
  }

  alignas(32) float inv_[3][kPacketSize];
  alignas(32) float inv_far_[3][kPacketSize];
  alignas(32) float t_min_[kPacketSize];
  alignas(32) float bound_[kPacketSize];
  float origin_[3];
  int near_row_[3], far_row_[3];  // per axis, the near / far row of the decoded planes
  int top_ = 0;
  // As ClosestWalk's: the tree's depth is bounded, and a node pushes at most eight children.
  Entry stack_[8 * 64];
};

/// Packets traced kPacketLanes at a time with their steps interleaved, so that one packet's
/// cache misses overlap the others' work: lane k takes the k-th of kPacketLanes equal runs of
/// the rays (coherent rays stay coherent within a lane) and cuts it into packets of up to
/// kPacketSize consecutive same_packet rays. `start(lane, first, count)` is called before the
/// packet rays[first, first + count) is traced in `lane`, `leaf(lane, j, ref, bound)` tests its
/// ray j against a leaf, `finish(lane, first, count)` after it, and `prefetch_leaf(ref)` starts
/// loading a leaf's data. A ray that shares a packet with no neighbour goes to `single(i)`
/// instead, which is faster for it than a packet of one. Fewer than kPacketLanes * kPacketSize
/// rays take fewer lanes, at least kPacketSize rays each where there are enough. Measured on the
/// bench's strokes (docs/performance.md): with packets of eight, two lanes were much faster than
/// one and four faster still; with packets of 32, eight lanes beat four on the 10M-triangle mesh
/// (about 1.4-1.6 against 1.3-1.4 times Embree) and matched them on the dragon, and sixteen were no
/// better.
inline constexpr int kPacketLanes = 8;

template <typename StartFn, typename LeafFn, typename PrefetchLeafFn, typename FinishFn,
          typename SingleFn>
void traverse_wide_packets(const WideBvh& bvh, std::span<const Ray> rays, StartFn&& start,
                           LeafFn&& leaf, PrefetchLeafFn&& prefetch_leaf, FinishFn&& finish,
                           SingleFn&& single) {
  // About 7 KB per walk: on the heap, so that callers on small thread stacks are safe.
  const auto walks = std::make_unique_for_overwrite<PacketWalk[]>(kPacketLanes);
  std::size_t next[kPacketLanes], end[kPacketLanes], first[kPacketLanes];
  int count[kPacketLanes];
  // Fewer lanes for few rays, so that each lane still fills its packets.
  const int lanes = static_cast<int>(
      std::clamp<std::size_t>(rays.size() / kPacketSize, std::size_t(1), kPacketLanes));
  // Starts lane k's next packet; false when the lane's run is done.
  auto begin_packet = [&](int k) {
    while (next[k] != end[k]) {
      const std::size_t i = next[k];
      std::size_t e = i + 1;
      while (e < end[k] && e - i < kPacketSize && same_packet(rays[i], rays[e]))
        ++e;
      next[k] = e;
      if (e == i + 1) {
        single(i);
        continue;
      }
      first[k] = i;
      count[k] = static_cast<int>(e - i);
      start(k, i, count[k]);
      walks[k].reset(rays.data() + i, count[k]);
      return true;
    }
    return false;
  };
  unsigned active = 0;
  for (int k = 0; k < lanes; ++k) {
    next[k] = rays.size() * k / lanes;
    end[k] = rays.size() * (k + 1) / lanes;
    if (begin_packet(k)) active |= 1u << k;
  }
  if (bvh.nodes.empty()) {  // nothing to visit: every packet is over at once
    for (int k = 0; k < lanes; ++k)
      for (bool more = (active >> k & 1) != 0; more; more = begin_packet(k))
        finish(k, first[k], count[k]);
    return;
  }
  while (active) {
    for (unsigned m = active; m; m &= m - 1) {
      const int k = __builtin_ctz(m);
      auto lane_leaf = [&](int j, std::uint32_t ref, float bound) {
        return leaf(k, j, ref, bound);
      };
      if (walks[k].step(bvh, lane_leaf, prefetch_leaf)) continue;
      finish(k, first[k], count[k]);
      if (!begin_packet(k)) active &= ~(1u << k);
    }
  }
}

}  // namespace sketch::detail
