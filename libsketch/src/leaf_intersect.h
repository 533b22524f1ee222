// Internal: the watertight ray/triangle test (triangle.h) on up to four triangles of a leaf at
// once, SSE, with exactly the scalar test's arithmetic and answers.
//
// A leaf's triangles are stored structure-of-arrays, without padding: for a leaf whose first
// slot is f and which holds c triangles, nine rows of c floats start at data + 9 f (v0.x v0.y
// v0.z v1.x ... v2.z), so row(vertex j, axis a) = data + 9 f + (3 j + a) c. A group of four
// lanes may read past the row into the next one (or into the array's 4-float tail padding);
// those lanes are masked off.
#pragma once

#include <immintrin.h>

#include <cstdint>

#include "sketch/triangle.h"

namespace sketch::detail {

inline constexpr int kLeafTailPadding = 4;

/// Per-ray constants of the four-lane test.
struct LeafRay {
  __m128 o[3];  // origin by permuted axis: o[0] along kx, o[1] ky, o[2] kz
  __m128 sx, sy, sz;
  int kx, ky, kz;
  explicit LeafRay(const WatertightRay& r) : kx(r.kx), ky(r.ky), kz(r.kz) {
    o[0] = _mm_set1_ps(r.origin[kx]);
    o[1] = _mm_set1_ps(r.origin[ky]);
    o[2] = _mm_set1_ps(r.origin[kz]);
    sx = _mm_set1_ps(r.sx);
    sy = _mm_set1_ps(r.sy);
    sz = _mm_set1_ps(r.sz);
  }
};

/// Results of one group: lanes set in the returned mask hit with t in (t_min, t_max).
struct LeafHits {
  alignas(16) float t[4];
  alignas(16) float b1[4];
  alignas(16) float b2[4];
};

/// Tests `lanes` (1..4) triangles whose rows start at data + base (row stride `stride`, lane
/// offset `lane0` within the rows). Returns the mask of hits and fills `out` for those lanes.
inline unsigned intersect_leaf4(const LeafRay& r, const float* data, std::uint32_t stride,
                                std::uint32_t lane0, int lanes, float t_min, float t_max,
                                LeafHits& out) {
  auto row = [&](int j, int a) { return _mm_loadu_ps(data + (3 * j + a) * stride + lane0); };
  __m128 px[3], py[3], pz[3];
  for (int j = 0; j < 3; ++j) {
    const __m128 rx = _mm_sub_ps(row(j, r.kx), r.o[0]);
    const __m128 ry = _mm_sub_ps(row(j, r.ky), r.o[1]);
    pz[j] = _mm_sub_ps(row(j, r.kz), r.o[2]);
    px[j] = _mm_sub_ps(rx, _mm_mul_ps(r.sx, pz[j]));
    py[j] = _mm_sub_ps(ry, _mm_mul_ps(r.sy, pz[j]));
  }
  // a = vertex 0, b = vertex 1, c = vertex 2, as in the scalar test.
  __m128 u = _mm_sub_ps(_mm_mul_ps(px[2], py[1]), _mm_mul_ps(py[2], px[1]));
  __m128 v = _mm_sub_ps(_mm_mul_ps(px[0], py[2]), _mm_mul_ps(py[0], px[2]));
  __m128 w = _mm_sub_ps(_mm_mul_ps(px[1], py[0]), _mm_mul_ps(py[1], px[0]));
  const unsigned valid = (1u << lanes) - 1;
  const __m128 zero = _mm_setzero_ps();
  const unsigned zeros =
      static_cast<unsigned>(_mm_movemask_ps(_mm_or_ps(
          _mm_or_ps(_mm_cmpeq_ps(u, zero), _mm_cmpeq_ps(v, zero)), _mm_cmpeq_ps(w, zero)))) &
      valid;
  if (zeros) [[unlikely]] {
    // An edge function rounded to zero: redo those lanes in double, as the scalar test does.
    alignas(16) float ax[4], ay[4], bx[4], by[4], cx[4], cy[4], uu[4], vv[4], ww[4];
    _mm_store_ps(ax, px[0]);
    _mm_store_ps(ay, py[0]);
    _mm_store_ps(bx, px[1]);
    _mm_store_ps(by, py[1]);
    _mm_store_ps(cx, px[2]);
    _mm_store_ps(cy, py[2]);
    _mm_store_ps(uu, u);
    _mm_store_ps(vv, v);
    _mm_store_ps(ww, w);
    for (int i = 0; i < 4; ++i) {
      if (!(zeros >> i & 1)) continue;
      uu[i] = static_cast<float>(double(cx[i]) * double(by[i]) - double(cy[i]) * double(bx[i]));
      vv[i] = static_cast<float>(double(ax[i]) * double(cy[i]) - double(ay[i]) * double(cx[i]));
      ww[i] = static_cast<float>(double(bx[i]) * double(ay[i]) - double(by[i]) * double(ax[i]));
    }
    u = _mm_load_ps(uu);
    v = _mm_load_ps(vv);
    w = _mm_load_ps(ww);
  }
  const __m128 any_neg =
      _mm_or_ps(_mm_or_ps(_mm_cmplt_ps(u, zero), _mm_cmplt_ps(v, zero)), _mm_cmplt_ps(w, zero));
  const __m128 any_pos =
      _mm_or_ps(_mm_or_ps(_mm_cmpgt_ps(u, zero), _mm_cmpgt_ps(v, zero)), _mm_cmpgt_ps(w, zero));
  const __m128 det = _mm_add_ps(_mm_add_ps(u, v), w);
  const __m128 reject = _mm_or_ps(_mm_and_ps(any_neg, any_pos), _mm_cmpeq_ps(det, zero));
  unsigned mask = valid & ~static_cast<unsigned>(_mm_movemask_ps(reject));
  if (!mask) return 0;

  const __m128 az = _mm_mul_ps(r.sz, pz[0]);
  const __m128 bz = _mm_mul_ps(r.sz, pz[1]);
  const __m128 cz = _mm_mul_ps(r.sz, pz[2]);
  const __m128 t_scaled =
      _mm_add_ps(_mm_add_ps(_mm_mul_ps(u, az), _mm_mul_ps(v, bz)), _mm_mul_ps(w, cz));
  // Multiplying by -1 where det < 0 flips the sign bit exactly, as the scalar test's `sign`.
  const __m128 sign = _mm_and_ps(det, _mm_set1_ps(-0.0f));
  const __m128 ts = _mm_xor_ps(t_scaled, sign);
  const __m128 ds = _mm_xor_ps(det, sign);
  const __m128 in_range = _mm_and_ps(_mm_cmpgt_ps(ts, _mm_mul_ps(_mm_set1_ps(t_min), ds)),
                                     _mm_cmplt_ps(ts, _mm_mul_ps(_mm_set1_ps(t_max), ds)));
  mask &= static_cast<unsigned>(_mm_movemask_ps(in_range));
  if (!mask) return 0;
  const __m128 inv_det = _mm_div_ps(_mm_set1_ps(1.0f), det);
  _mm_store_ps(out.t, _mm_mul_ps(t_scaled, inv_det));
  _mm_store_ps(out.b1, _mm_mul_ps(v, inv_det));
  _mm_store_ps(out.b2, _mm_mul_ps(w, inv_det));
  return mask;
}

}  // namespace sketch::detail
