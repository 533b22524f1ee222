// Internal: one ray against the eight child boxes of a WideNode, and the closest-hit and any-hit
// traversals of a WideBvh. AVX when the library is compiled for it (SKETCH_SIMD=avx2), two SSE
// halves otherwise; both compute the same conservative slab test as slab_test() in bbox.h.
#pragma once

#include <immintrin.h>

#include <cmath>
#include <cstdint>

#include "sketch/bbox.h"
#include "sketch/ray.h"
#include "sketch/wide_bvh.h"

namespace sketch::detail {

/// A ray prepared for wide box tests: origin, inverse direction (and grown for the far plane),
/// and which bounds row is the near / far plane on each axis.
struct WideRay {
  float origin[3];
  float inv[3];
  float inv_far[3];
  int near_row[3];
  int far_row[3];
  explicit WideRay(const Ray& ray) {
    for (int a = 0; a < 3; ++a) {
      origin[a] = ray.origin[a];
      inv[a] = 1.0f / ray.direction[a];
      inv_far[a] = inv[a] * kSlabFarGrowth;
      const bool negative = std::signbit(ray.direction[a]);
      near_row[a] = negative ? 3 + a : a;
      far_row[a] = negative ? a : 3 + a;
    }
  }
};

/// Bit s set when the ray enters child s's box with t in [t_min, t_max]; t_near[s] is where.
inline unsigned intersect_children(const WideNode& node, const WideRay& r, float t_min, float t_max,
                                   float* t_near) {
#if defined(__AVX__)
  __m256 tn = _mm256_set1_ps(t_min);
  __m256 tf = _mm256_set1_ps(t_max);
  for (int a = 0; a < 3; ++a) {
    const __m256 o = _mm256_set1_ps(r.origin[a]);
    const __m256 t0 = _mm256_mul_ps(_mm256_sub_ps(_mm256_load_ps(node.bounds[r.near_row[a]]), o),
                                    _mm256_set1_ps(r.inv[a]));
    const __m256 t1 = _mm256_mul_ps(_mm256_sub_ps(_mm256_load_ps(node.bounds[r.far_row[a]]), o),
                                    _mm256_set1_ps(r.inv_far[a]));
    // max/min return their second operand when the first is NaN (0 * inf on a slab the ray
    // runs along): the slab then does not cull, as in slab_test.
    tn = _mm256_max_ps(t0, tn);
    tf = _mm256_min_ps(t1, tf);
  }
  _mm256_storeu_ps(t_near, tn);
  return static_cast<unsigned>(_mm256_movemask_ps(_mm256_cmp_ps(tn, tf, _CMP_LE_OQ)));
#else
  unsigned mask = 0;
  for (int half = 0; half < 2; ++half) {
    const int off = 4 * half;
    __m128 tn = _mm_set1_ps(t_min);
    __m128 tf = _mm_set1_ps(t_max);
    for (int a = 0; a < 3; ++a) {
      const __m128 o = _mm_set1_ps(r.origin[a]);
      const __m128 t0 = _mm_mul_ps(_mm_sub_ps(_mm_load_ps(node.bounds[r.near_row[a]] + off), o),
                                   _mm_set1_ps(r.inv[a]));
      const __m128 t1 = _mm_mul_ps(_mm_sub_ps(_mm_load_ps(node.bounds[r.far_row[a]] + off), o),
                                   _mm_set1_ps(r.inv_far[a]));
      tn = _mm_max_ps(t0, tn);
      tf = _mm_min_ps(t1, tf);
    }
    _mm_storeu_ps(t_near + off, tn);
    mask |= static_cast<unsigned>(_mm_movemask_ps(_mm_cmple_ps(tn, tf))) << off;
  }
  return mask;
#endif
}

/// Relative slack on the pruning bound: boxes and triangles are pruned only beyond
/// best_t * (1 + kPruneSlack), so a triangle whose computed t ties with (or rounds just below)
/// the best is never skipped because of rounding. Results then depend on the set of hits alone,
/// not on the visiting order (see WideTraversal::closest).
inline constexpr float kPruneSlack = 1.0f / 65536.0f;

inline float prune_bound(float best_t, float ray_t_max) {
  const float b = best_t + (best_t < 0 ? -best_t : best_t) * kPruneSlack;
  return b < ray_t_max ? b : ray_t_max;
}

/// Starts loading a pushed child's node (all four cache lines) while the nearer one is visited.
inline void prefetch(const WideBvh& bvh, std::uint64_t ref) {
  if (wide_is_leaf(ref)) return;
  const char* p = reinterpret_cast<const char*>(bvh.nodes.data() + ref);
  for (int line = 0; line < 4; ++line)
    _mm_prefetch(p + 64 * line, _MM_HINT_T0);
}

/// Closest-hit traversal, near child first. `leaf(ref, bound)` tests a leaf and returns the new
/// pruning bound. `skip` is a leaf reference already tested by the caller (0: none).
template <typename LeafFn>
void traverse_wide_closest(const WideBvh& bvh, const Ray& ray, float bound, std::uint64_t skip,
                           LeafFn&& leaf) {
  if (bvh.nodes.empty()) return;
  const WideRay r(ray);
  struct Entry {
    std::uint64_t ref;
    float t;
  };
  Entry stack[8 * 64];
  int top = 0;
  stack[top++] = {0, ray.t_min};
  alignas(32) float tn[kWideArity];
  while (top > 0) {
    const Entry e = stack[--top];
    if (e.t > bound) continue;
    std::uint64_t ref = e.ref;
    for (;;) {
      if (wide_is_leaf(ref)) {
        if (ref != skip) bound = leaf(ref, bound);
        break;
      }
      const WideNode& node = bvh.nodes[ref];
      unsigned mask = intersect_children(node, r, ray.t_min, bound, tn);
      if (mask == 0) break;
      int s = __builtin_ctz(mask);
      mask &= mask - 1;
      if (mask == 0) {  // one child: go straight on
        ref = node.child[s];
        continue;
      }
      // Several: sort by entry distance, push all but the nearest far-to-near, go to the nearest.
      Entry hits[kWideArity];
      int n = 0;
      hits[n++] = {node.child[s], tn[s]};
      while (mask) {
        s = __builtin_ctz(mask);
        mask &= mask - 1;
        Entry x{node.child[s], tn[s]};
        int i = n++;
        while (i > 0 && hits[i - 1].t < x.t) {  // descending order
          hits[i] = hits[i - 1];
          --i;
        }
        hits[i] = x;
      }
      for (int i = 0; i < n - 1; ++i) {
        stack[top++] = hits[i];
        prefetch(bvh, hits[i].ref);
      }
      ref = hits[n - 1].ref;
    }
  }
}

/// Any-hit traversal: stops when `leaf(ref)` returns true.
template <typename LeafFn>
bool traverse_wide_any(const WideBvh& bvh, const Ray& ray, LeafFn&& leaf) {
  if (bvh.nodes.empty()) return false;
  const WideRay r(ray);
  std::uint64_t stack[8 * 64];
  int top = 0;
  stack[top++] = 0;
  alignas(32) float tn[kWideArity];
  while (top > 0) {
    const std::uint64_t ref = stack[--top];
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
