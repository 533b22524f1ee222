// Internal: the watertight ray/triangle test (triangle.h) on the triangles of a leaf at once,
// eight lanes with AVX (SKETCH_SIMD=avx2), four with SSE, with exactly the scalar test's
// arithmetic and answers.
//
// A leaf's triangles are stored structure-of-arrays, without padding: for a leaf whose first
// slot is f and which holds c triangles, nine rows of c floats start at data + 9 f (v0.x v0.y
// v0.z v1.x ... v2.z), so row(vertex j, axis a) = data + 9 f + (3 j + a) c. A group of lanes may
// read past the row into the next one (or into the array's tail padding); those lanes are
// masked off.
#pragma once

#include <immintrin.h>

#include <cstdint>

#include "sketch/triangle.h"

namespace sketch::detail {

/// One SIMD register of floats, with the few operations the test needs.
struct Lanes {
#if defined(__AVX__)
  static constexpr int kCount = 8;
  __m256 v;
  static Lanes set1(float x) {
    return {_mm256_set1_ps(x)};
  }
  static Lanes loadu(const float* p) {
    return {_mm256_loadu_ps(p)};
  }
  static Lanes load(const float* p) {
    return {_mm256_load_ps(p)};
  }
  void store(float* p) const {
    _mm256_store_ps(p, v);
  }
  friend Lanes operator+(Lanes a, Lanes b) {
    return {_mm256_add_ps(a.v, b.v)};
  }
  friend Lanes operator-(Lanes a, Lanes b) {
    return {_mm256_sub_ps(a.v, b.v)};
  }
  friend Lanes operator*(Lanes a, Lanes b) {
    return {_mm256_mul_ps(a.v, b.v)};
  }
  friend Lanes operator/(Lanes a, Lanes b) {
    return {_mm256_div_ps(a.v, b.v)};
  }
  friend Lanes operator|(Lanes a, Lanes b) {
    return {_mm256_or_ps(a.v, b.v)};
  }
  friend Lanes operator&(Lanes a, Lanes b) {
    return {_mm256_and_ps(a.v, b.v)};
  }
  friend Lanes operator^(Lanes a, Lanes b) {
    return {_mm256_xor_ps(a.v, b.v)};
  }
  friend Lanes operator==(Lanes a, Lanes b) {
    return {_mm256_cmp_ps(a.v, b.v, _CMP_EQ_OQ)};
  }
  friend Lanes operator<(Lanes a, Lanes b) {
    return {_mm256_cmp_ps(a.v, b.v, _CMP_LT_OQ)};
  }
  friend Lanes operator>(Lanes a, Lanes b) {
    return {_mm256_cmp_ps(a.v, b.v, _CMP_GT_OQ)};
  }
  unsigned mask() const {
    return static_cast<unsigned>(_mm256_movemask_ps(v));
  }
#else
  static constexpr int kCount = 4;
  __m128 v;
  static Lanes set1(float x) {
    return {_mm_set1_ps(x)};
  }
  static Lanes loadu(const float* p) {
    return {_mm_loadu_ps(p)};
  }
  static Lanes load(const float* p) {
    return {_mm_load_ps(p)};
  }
  void store(float* p) const {
    _mm_store_ps(p, v);
  }
  friend Lanes operator+(Lanes a, Lanes b) {
    return {_mm_add_ps(a.v, b.v)};
  }
  friend Lanes operator-(Lanes a, Lanes b) {
    return {_mm_sub_ps(a.v, b.v)};
  }
  friend Lanes operator*(Lanes a, Lanes b) {
    return {_mm_mul_ps(a.v, b.v)};
  }
  friend Lanes operator/(Lanes a, Lanes b) {
    return {_mm_div_ps(a.v, b.v)};
  }
  friend Lanes operator|(Lanes a, Lanes b) {
    return {_mm_or_ps(a.v, b.v)};
  }
  friend Lanes operator&(Lanes a, Lanes b) {
    return {_mm_and_ps(a.v, b.v)};
  }
  friend Lanes operator^(Lanes a, Lanes b) {
    return {_mm_xor_ps(a.v, b.v)};
  }
  friend Lanes operator==(Lanes a, Lanes b) {
    return {_mm_cmpeq_ps(a.v, b.v)};
  }
  friend Lanes operator<(Lanes a, Lanes b) {
    return {_mm_cmplt_ps(a.v, b.v)};
  }
  friend Lanes operator>(Lanes a, Lanes b) {
    return {_mm_cmpgt_ps(a.v, b.v)};
  }
  unsigned mask() const {
    return static_cast<unsigned>(_mm_movemask_ps(v));
  }
#endif
};

/// Triangles tested together by one intersect_leaf call.
inline constexpr int kLeafLanes = Lanes::kCount;
/// Floats after the last leaf's rows that a group may read (and mask off).
inline constexpr int kLeafTailPadding = kLeafLanes;

/// Per-ray constants of the test.
struct LeafRay {
  Lanes o[3];  // origin by permuted axis: o[0] along kx, o[1] ky, o[2] kz
  Lanes sx, sy, sz;
  int kx, ky, kz;
  explicit LeafRay(const WatertightRay& r)
      : o{Lanes::set1(r.origin[r.kx]), Lanes::set1(r.origin[r.ky]), Lanes::set1(r.origin[r.kz])},
        sx(Lanes::set1(r.sx)),
        sy(Lanes::set1(r.sy)),
        sz(Lanes::set1(r.sz)),
        kx(r.kx),
        ky(r.ky),
        kz(r.kz) {}
};

/// Results of one group: lanes set in the returned mask hit with t in (t_min, t_max).
struct LeafHits {
  alignas(32) float t[kLeafLanes];
  alignas(32) float b1[kLeafLanes];
  alignas(32) float b2[kLeafLanes];
};

/// Tests `lanes` (1..kLeafLanes) triangles whose rows start at data (row stride `stride`, lane
/// offset `lane0` within the rows). Returns the mask of hits and fills `out` for those lanes.
inline unsigned intersect_leaf(const LeafRay& r, const float* data, std::uint32_t stride,
                               std::uint32_t lane0, int lanes, float t_min, float t_max,
                               LeafHits& out) {
  auto row = [&](int j, int a) { return Lanes::loadu(data + (3 * j + a) * stride + lane0); };
  Lanes px[3], py[3], pz[3];
  for (int j = 0; j < 3; ++j) {
    const Lanes rx = row(j, r.kx) - r.o[0];
    const Lanes ry = row(j, r.ky) - r.o[1];
    pz[j] = row(j, r.kz) - r.o[2];
    px[j] = rx - r.sx * pz[j];
    py[j] = ry - r.sy * pz[j];
  }
  // a = vertex 0, b = vertex 1, c = vertex 2, as in the scalar test.
  Lanes u = px[2] * py[1] - py[2] * px[1];
  Lanes v = px[0] * py[2] - py[0] * px[2];
  Lanes w = px[1] * py[0] - py[1] * px[0];
  const unsigned valid = (1u << lanes) - 1;
  const Lanes zero = Lanes::set1(0.0f);
  const unsigned zeros = ((u == zero) | (v == zero) | (w == zero)).mask() & valid;
  if (zeros) [[unlikely]] {
    // An edge function rounded to zero: redo those lanes in double, as the scalar test does.
    alignas(32) float ax[kLeafLanes], ay[kLeafLanes], bx[kLeafLanes], by[kLeafLanes],
        cx[kLeafLanes], cy[kLeafLanes], uu[kLeafLanes], vv[kLeafLanes], ww[kLeafLanes];
    px[0].store(ax);
    py[0].store(ay);
    px[1].store(bx);
    py[1].store(by);
    px[2].store(cx);
    py[2].store(cy);
    u.store(uu);
    v.store(vv);
    w.store(ww);
    for (int i = 0; i < kLeafLanes; ++i) {
      if (!(zeros >> i & 1)) continue;
      uu[i] = static_cast<float>(double(cx[i]) * double(by[i]) - double(cy[i]) * double(bx[i]));
      vv[i] = static_cast<float>(double(ax[i]) * double(cy[i]) - double(ay[i]) * double(cx[i]));
      ww[i] = static_cast<float>(double(bx[i]) * double(ay[i]) - double(by[i]) * double(ax[i]));
    }
    u = Lanes::load(uu);
    v = Lanes::load(vv);
    w = Lanes::load(ww);
  }
  const Lanes any_neg = (u < zero) | (v < zero) | (w < zero);
  const Lanes any_pos = (u > zero) | (v > zero) | (w > zero);
  const Lanes det = u + v + w;
  unsigned mask = valid & ~((any_neg & any_pos) | (det == zero)).mask();
  if (!mask) return 0;

  const Lanes az = r.sz * pz[0];
  const Lanes bz = r.sz * pz[1];
  const Lanes cz = r.sz * pz[2];
  const Lanes t_scaled = u * az + v * bz + w * cz;
  // Multiplying by -1 where det < 0 flips the sign bit exactly, as the scalar test's `sign`.
  const Lanes sign = det & Lanes::set1(-0.0f);
  const Lanes ts = t_scaled ^ sign;
  const Lanes ds = det ^ sign;
  mask &= ((ts > Lanes::set1(t_min) * ds) & (ts < Lanes::set1(t_max) * ds)).mask();
  if (!mask) return 0;
  const Lanes inv_det = Lanes::set1(1.0f) / det;
  (t_scaled * inv_det).store(out.t);
  (v * inv_det).store(out.b1);
  (w * inv_det).store(out.b2);
  return mask;
}

}  // namespace sketch::detail
