// SPDX-License-Identifier: BSD-3-Clause
// Internal: the bins of the binned SAH builder (Wald 2007), filled with SSE2: each bin keeps the
// bounds of the primitive boxes whose centre falls in it, on each of the three axes at once.
#pragma once

#include <immintrin.h>

#include <cstddef>
#include <cstdint>
#include <limits>

#include "prim_ref.h"

namespace sketch::detail {

inline constexpr int kMaxBins = 256;

/// The lane-wise signed minimum (SSE4.1's _mm_min_epi32) in SSE2, so that the builder needs no
/// -march flag: only the query kernels are built for SKETCH_SIMD's level (simd_support.h).
inline __m128i min_epi32(__m128i a, __m128i b) {
  const __m128i a_greater = _mm_cmpgt_epi32(a, b);
  return _mm_or_si128(_mm_and_si128(a_greater, b), _mm_andnot_si128(a_greater, a));
}

/// The bin index of centre coordinate `c`: the scalar form, used by the partition; fill()
/// computes exactly the same in SIMD.
inline int bin_of(float c, float lower, float scale, int bins) {
  const int k = static_cast<int>((c - lower) * scale);
  return k < bins - 1 ? k : bins - 1;
}

struct alignas(16) Bin {
  __m128 lower, upper;  // xyz; the fourth lane is unused
  std::uint32_t count;

  void reset() {
    lower = _mm_set1_ps(std::numeric_limits<float>::infinity());
    upper = _mm_set1_ps(-std::numeric_limits<float>::infinity());
    count = 0;
  }
  void grow(const Bin& b) {
    lower = _mm_min_ps(lower, b.lower);
    upper = _mm_max_ps(upper, b.upper);
    count += b.count;
  }
};

/// Half the surface area of the box [lower, upper] (xyz lanes), as BBox::half_area computes it
/// for a non-empty box: (dx dy + dy dz) + dz dx.
inline float half_area(__m128 lower, __m128 upper) {
  const __m128 d = _mm_sub_ps(upper, lower);
  const __m128 p = _mm_mul_ps(d, _mm_shuffle_ps(d, d, _MM_SHUFFLE(3, 0, 2, 1)));  // xy yz zx
  const __m128 xy_yz = _mm_add_ss(p, _mm_shuffle_ps(p, p, _MM_SHUFFLE(1, 1, 1, 1)));
  return _mm_cvtss_f32(_mm_add_ss(xy_yz, _mm_movehl_ps(p, p)));
}

/// A split plane after bin `plane` and its SAH cost: area times count on each side.
struct PlaneCost {
  float cost;
  int plane;
};

/// Bins on each axis, not constructed: reset() initialises the ones in use.
struct AxisBins {
  Bin bin[3][kMaxBins];

  void reset(int bins) {
    for (auto& axis : bin)
      for (int k = 0; k < bins; ++k)
        axis[k].reset();
  }
  /// Adds another chunk's bins (the first `bins` on each axis).
  void merge(const AxisBins& o, int bins) {
    for (int a = 0; a < 3; ++a)
      for (int k = 0; k < bins; ++k)
        bin[a][k].grow(o.bin[a][k]);
  }

  /// The cheapest of the bins - 1 planes on `axis` (the first of equal ones).
  PlaneCost cheapest_plane(int axis, int bins) const {
    const Bin* b = bin[axis];
    float right_cost[kMaxBins];
    Bin acc;
    acc.reset();
    for (int k = bins - 1; k > 0; --k) {  // right side of a plane after bin k-1
      acc.grow(b[k]);
      right_cost[k] =
          acc.count ? half_area(acc.lower, acc.upper) * static_cast<float>(acc.count) : 0.0f;
    }
    PlaneCost best{std::numeric_limits<float>::infinity(), 0};
    acc.reset();
    for (int k = 0; k < bins - 1; ++k) {
      acc.grow(b[k]);
      const float left =
          acc.count ? half_area(acc.lower, acc.upper) * static_cast<float>(acc.count) : 0.0f;
      const float cost = left + right_cost[k + 1];
      if (cost < best.cost) best = {cost, k};
    }
    return best;
  }

  /// Adds refs[lo, hi) to the bins given the centroid bounds' lower corner and the per-axis
  /// scale bins / extent (0 on a flat axis: everything in bin 0).
  void fill(const PrimRef* refs, std::uint32_t lo, std::uint32_t hi, const float* lower,
            const float* scale, int bins) {
    const __m128 l = _mm_setr_ps(lower[0], lower[1], lower[2], 0.0f);
    const __m128 s = _mm_setr_ps(scale[0], scale[1], scale[2], 0.0f);
    const __m128i last = _mm_set1_epi32(bins - 1);
    alignas(16) std::int32_t k[4];
    for (std::uint32_t i = lo; i < hi; ++i) {
      const PrimRef& r = refs[i];
      const __m128 box_lower = _mm_loadu_ps(&r.box.lower.x);
      const __m128 box_upper = _mm_loadu_ps(&r.box.upper.x);
      const __m128 c = _mm_setr_ps(r.center.x, r.center.y, r.center.z, 0.0f);
      const __m128i raw = _mm_cvttps_epi32(_mm_mul_ps(_mm_sub_ps(c, l), s));
      _mm_store_si128(reinterpret_cast<__m128i*>(k), min_epi32(raw, last));
      for (int a = 0; a < 3; ++a) {
        Bin& b = bin[a][k[a]];
        b.lower = _mm_min_ps(b.lower, box_lower);
        b.upper = _mm_max_ps(b.upper, box_upper);
        ++b.count;
      }
    }
  }
};

}  // namespace sketch::detail
