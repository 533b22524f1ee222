// SPDX-License-Identifier: BSD-3-Clause
// Internal: eight floats, one per child slot of a WideNode or one per triangle of a leaf, in one
// AVX register when the library is compiled for it (SKETCH_SIMD=avx2) and in two SSE registers
// otherwise, with the few operations the box and triangle tests need. Both give the same results
// lane for lane: every operation is the same IEEE operation on each lane.
#pragma once

#include <immintrin.h>

#include <cstdint>
#include <cstring>

namespace sketch::detail {

struct Float8 {
#if defined(__AVX__)
  __m256 v;

  static Float8 set1(float x) {
    return {_mm256_set1_ps(x)};
  }
  /// The float whose bits are `bits`, in every lane.
  static Float8 set1_bits(std::uint32_t bits) {
    return {_mm256_castsi256_ps(_mm256_set1_epi32(static_cast<int>(bits)))};
  }
  /// Eight unsigned bytes, converted exactly.
  static Float8 from_bytes(const unsigned char* p) {
    const __m128i b = _mm_loadl_epi64(reinterpret_cast<const __m128i*>(p));
    return {_mm256_cvtepi32_ps(_mm256_cvtepu8_epi32(b))};
  }
  static Float8 load(const float* p) {
    return {_mm256_loadu_ps(p)};
  }
  void store(float* p) const {
    _mm256_storeu_ps(p, v);
  }
  friend Float8 operator+(Float8 a, Float8 b) {
    return {_mm256_add_ps(a.v, b.v)};
  }
  friend Float8 operator-(Float8 a, Float8 b) {
    return {_mm256_sub_ps(a.v, b.v)};
  }
  friend Float8 operator*(Float8 a, Float8 b) {
    return {_mm256_mul_ps(a.v, b.v)};
  }
  friend Float8 operator/(Float8 a, Float8 b) {
    return {_mm256_div_ps(a.v, b.v)};
  }
  friend Float8 operator|(Float8 a, Float8 b) {
    return {_mm256_or_ps(a.v, b.v)};
  }
  friend Float8 operator&(Float8 a, Float8 b) {
    return {_mm256_and_ps(a.v, b.v)};
  }
  friend Float8 operator^(Float8 a, Float8 b) {
    return {_mm256_xor_ps(a.v, b.v)};
  }
  /// minps / maxps: the second operand where either is NaN.
  friend Float8 min(Float8 a, Float8 b) {
    return {_mm256_min_ps(a.v, b.v)};
  }
  friend Float8 max(Float8 a, Float8 b) {
    return {_mm256_max_ps(a.v, b.v)};
  }
  /// Comparisons give all-ones lanes where true (false where either is NaN).
  friend Float8 operator==(Float8 a, Float8 b) {
    return {_mm256_cmp_ps(a.v, b.v, _CMP_EQ_OQ)};
  }
  friend Float8 operator<(Float8 a, Float8 b) {
    return {_mm256_cmp_ps(a.v, b.v, _CMP_LT_OQ)};
  }
  friend Float8 operator>(Float8 a, Float8 b) {
    return {_mm256_cmp_ps(a.v, b.v, _CMP_GT_OQ)};
  }
  friend Float8 operator<=(Float8 a, Float8 b) {
    return {_mm256_cmp_ps(a.v, b.v, _CMP_LE_OQ)};
  }
  /// `yes` in the lanes where `mask` is all ones, `no` elsewhere.
  static Float8 select(Float8 mask, Float8 yes, Float8 no) {
    return {_mm256_blendv_ps(no.v, yes.v, mask.v)};
  }
  /// Bit s set where lane s has its sign bit set (all-ones lanes of a comparison).
  unsigned mask() const {
    return static_cast<unsigned>(_mm256_movemask_ps(v));
  }
#else
  __m128 lo, hi;

  static Float8 set1(float x) {
    return {_mm_set1_ps(x), _mm_set1_ps(x)};
  }
  static Float8 set1_bits(std::uint32_t bits) {
    const __m128 b = _mm_castsi128_ps(_mm_set1_epi32(static_cast<int>(bits)));
    return {b, b};
  }
  static Float8 from_bytes(const unsigned char* p) {
    std::int32_t four[2];
    std::memcpy(four, p, sizeof four);
    return {_mm_cvtepi32_ps(_mm_cvtepu8_epi32(_mm_cvtsi32_si128(four[0]))),
            _mm_cvtepi32_ps(_mm_cvtepu8_epi32(_mm_cvtsi32_si128(four[1])))};
  }
  static Float8 load(const float* p) {
    return {_mm_loadu_ps(p), _mm_loadu_ps(p + 4)};
  }
  void store(float* p) const {
    _mm_storeu_ps(p, lo);
    _mm_storeu_ps(p + 4, hi);
  }
  friend Float8 operator+(Float8 a, Float8 b) {
    return {_mm_add_ps(a.lo, b.lo), _mm_add_ps(a.hi, b.hi)};
  }
  friend Float8 operator-(Float8 a, Float8 b) {
    return {_mm_sub_ps(a.lo, b.lo), _mm_sub_ps(a.hi, b.hi)};
  }
  friend Float8 operator*(Float8 a, Float8 b) {
    return {_mm_mul_ps(a.lo, b.lo), _mm_mul_ps(a.hi, b.hi)};
  }
  friend Float8 operator/(Float8 a, Float8 b) {
    return {_mm_div_ps(a.lo, b.lo), _mm_div_ps(a.hi, b.hi)};
  }
  friend Float8 operator|(Float8 a, Float8 b) {
    return {_mm_or_ps(a.lo, b.lo), _mm_or_ps(a.hi, b.hi)};
  }
  friend Float8 operator&(Float8 a, Float8 b) {
    return {_mm_and_ps(a.lo, b.lo), _mm_and_ps(a.hi, b.hi)};
  }
  friend Float8 operator^(Float8 a, Float8 b) {
    return {_mm_xor_ps(a.lo, b.lo), _mm_xor_ps(a.hi, b.hi)};
  }
  friend Float8 min(Float8 a, Float8 b) {
    return {_mm_min_ps(a.lo, b.lo), _mm_min_ps(a.hi, b.hi)};
  }
  friend Float8 max(Float8 a, Float8 b) {
    return {_mm_max_ps(a.lo, b.lo), _mm_max_ps(a.hi, b.hi)};
  }
  friend Float8 operator==(Float8 a, Float8 b) {
    return {_mm_cmpeq_ps(a.lo, b.lo), _mm_cmpeq_ps(a.hi, b.hi)};
  }
  friend Float8 operator<(Float8 a, Float8 b) {
    return {_mm_cmplt_ps(a.lo, b.lo), _mm_cmplt_ps(a.hi, b.hi)};
  }
  friend Float8 operator>(Float8 a, Float8 b) {
    return {_mm_cmpgt_ps(a.lo, b.lo), _mm_cmpgt_ps(a.hi, b.hi)};
  }
  friend Float8 operator<=(Float8 a, Float8 b) {
    return {_mm_cmple_ps(a.lo, b.lo), _mm_cmple_ps(a.hi, b.hi)};
  }
  static Float8 select(Float8 mask, Float8 yes, Float8 no) {
    return {_mm_blendv_ps(no.lo, yes.lo, mask.lo), _mm_blendv_ps(no.hi, yes.hi, mask.hi)};
  }
  unsigned mask() const {
    return static_cast<unsigned>(_mm_movemask_ps(lo)) | static_cast<unsigned>(_mm_movemask_ps(hi))
                                                            << 4;
  }
#endif
};

}  // namespace sketch::detail
