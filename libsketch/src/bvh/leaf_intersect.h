// SPDX-License-Identifier: BSD-3-Clause
// Internal: the watertight ray/triangle test (triangle.h) on up to eight triangles of a leaf at
// once (Float8: one AVX register with SKETCH_SIMD=avx2, two SSE registers otherwise), with
// exactly the scalar test's arithmetic and answers.
//
// A leaf's data is one block of kLeafWords words per triangle: for a leaf whose first slot is f
// and which holds c triangles, the block starts at data + kLeafWords f with nine rows of c
// floats (v0.x v0.y v0.z v1.x ... v2.z), so row(vertex j, axis a) = block + (3 j + a) c, and then
// the c triangle ids (as the bits of floats), so that one prefetch of the block brings all a leaf
// test reads. A group of lanes may read past a row into the next one (or into the array's tail
// padding); those lanes are masked off.
#pragma once

#include <immintrin.h>

#include <cstdint>
#include <cstring>

#include "float8.h"
#include "sketch/geometry/triangle.h"

namespace sketch::detail {

/// Triangles tested together by one intersect_leaf call.
inline constexpr int kLeafLanes = 8;
/// Floats after the last leaf's block that a group may read (and mask off).
inline constexpr int kLeafTailPadding = kLeafLanes;
/// Words per triangle in a leaf block: nine coordinates and the triangle id.
inline constexpr int kLeafWords = 10;

/// The id of triangle i of the leaf of `count` triangles whose block starts at `block`.
inline std::uint32_t leaf_triangle_id(const float* block, std::uint32_t count, std::uint32_t i) {
  std::uint32_t id;
  std::memcpy(&id, block + 9 * count + i, sizeof id);
  return id;
}
inline void set_leaf_triangle_id(float* block, std::uint32_t count, std::uint32_t i,
                                 std::uint32_t id) {
  std::memcpy(block + 9 * count + i, &id, sizeof id);
}

/// Per-ray constants of the test (scalars, broadcast where used: a packet keeps one per ray).
struct LeafRay {
  float o[3];  // origin by permuted axis: o[0] along kx, o[1] ky, o[2] kz
  float sx, sy, sz;
  int kx, ky, kz;
  explicit LeafRay(const WatertightRay& r)
      : o{r.origin[r.kx], r.origin[r.ky], r.origin[r.kz]},
        sx(r.sx),
        sy(r.sy),
        sz(r.sz),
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
  auto row = [&](int j, int a) { return Float8::load(data + (3 * j + a) * stride + lane0); };
  const Float8 ox = Float8::set1(r.o[0]), oy = Float8::set1(r.o[1]), oz = Float8::set1(r.o[2]);
  const Float8 sx = Float8::set1(r.sx), sy = Float8::set1(r.sy), sz = Float8::set1(r.sz);
  Float8 px[3], py[3], pz[3];
  for (int j = 0; j < 3; ++j) {
    const Float8 rx = row(j, r.kx) - ox;
    const Float8 ry = row(j, r.ky) - oy;
    pz[j] = row(j, r.kz) - oz;
    px[j] = rx - sx * pz[j];
    py[j] = ry - sy * pz[j];
  }
  // a = vertex 0, b = vertex 1, c = vertex 2, as in the scalar test.
  Float8 u = px[2] * py[1] - py[2] * px[1];
  Float8 v = px[0] * py[2] - py[0] * px[2];
  Float8 w = px[1] * py[0] - py[1] * px[0];
  const unsigned valid = (1u << lanes) - 1;
  const Float8 zero = Float8::set1(0.0f);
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
    u = Float8::load(uu);
    v = Float8::load(vv);
    w = Float8::load(ww);
  }
  const Float8 any_neg = (u < zero) | (v < zero) | (w < zero);
  const Float8 any_pos = (u > zero) | (v > zero) | (w > zero);
  const Float8 det = u + v + w;
  unsigned mask = valid & ~((any_neg & any_pos) | (det == zero)).mask();
  if (!mask) return 0;

  const Float8 az = sz * pz[0];
  const Float8 bz = sz * pz[1];
  const Float8 cz = sz * pz[2];
  const Float8 t_scaled = u * az + v * bz + w * cz;
  // Multiplying by -1 where det < 0 flips the sign bit exactly, as the scalar test's `sign`.
  const Float8 sign = det & Float8::set1(-0.0f);
  const Float8 ts = t_scaled ^ sign;
  const Float8 ds = det ^ sign;
  mask &= ((ts > Float8::set1(t_min) * ds) & (ts < Float8::set1(t_max) * ds)).mask();
  if (!mask) return 0;
  const Float8 inv_det = Float8::set1(1.0f) / det;
  (t_scaled * inv_det).store(out.t);
  (v * inv_det).store(out.b1);
  (w * inv_det).store(out.b2);
  return mask;
}

}  // namespace sketch::detail
