// SPDX-License-Identifier: BSD-3-Clause
// An 8-wide BVH collapsed from the binary tree of bvh.h, for SIMD traversal, with compressed
// nodes.
//
// Each WideNode holds the boxes of up to eight children quantized to 8 bits per plane (after
// Ylitie, Karras and Laine, "Efficient incoherent ray traversal on GPUs through compressed wide
// BVHs", 2017): a plane is origin + q * 2^e on its axis, and every child box is rounded outward,
// checked in the float arithmetic the traversal uses, so the decoded box always contains the
// exact one and the slab test stays conservative. The planes are stored structure-of-arrays (one
// row of eight bytes per plane) so one ray is tested against all eight boxes at once. A node is
// 96 bytes, two cache lines, against 256 for float boxes. Each child has a 32-bit reference: an
// inner child's node index, or a leaf's range of primitive slots in the binary tree's
// primitive_indices (the wide tree shares that array; it owns no primitives). nodes[0] is the
// root.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <vector>

#include "sketch/bvh/bvh.h"
#include "sketch/bvh/huge_page_allocator.h"
#include "sketch/cancel.h"
#include "sketch/geometry/bbox.h"

namespace sketch {

inline constexpr int kWideArity = 8;

struct alignas(32) WideNode {
  /// The grid's corner: the lower corner of the union of the children's boxes.
  float origin[3];
  /// The grid's spacing on each axis is 2^(exponent - 127): the bits of that float's exponent.
  std::uint8_t exponent[3];
  /// Bit s set: slot s holds a child.
  std::uint8_t valid;
  /// q[r][slot]: rows 0-2 the lower x, y, z of each child's box, rows 3-5 the upper, in grid
  /// steps from origin.
  std::uint8_t q[6][kWideArity];
  /// Inner child: its node index; leaf: see wide_leaf_ref.
  std::uint32_t child[kWideArity];

  /// The bits of the grid spacing 2^(e - 127) for biased exponent `e` (a normal float).
  static constexpr std::uint32_t spacing_bits(std::uint32_t e) { return e << 23; }
  static float spacing_of(std::uint32_t e) {
    const std::uint32_t bits = spacing_bits(e);
    float s;
    std::memcpy(&s, &bits, sizeof s);
    return s;
  }
  /// The decode of a plane: the one float formula the builder checks its rounding with and the
  /// traversal evaluates (in SIMD, the same operations).
  static float decode(float origin, int q, float spacing) {
    return origin + static_cast<float>(q) * spacing;
  }

  float spacing(int axis) const { return spacing_of(exponent[axis]); }
  /// Plane `row` of child `slot`, decoded exactly as the traversal decodes it.
  float plane(int row, int slot) const {
    return decode(origin[row % 3], q[row][slot], spacing(row % 3));
  }
  /// The box the traversal tests for child `slot`: contains the child's exact box.
  BBox child_box(int slot) const {
    BBox b;
    for (int a = 0; a < 3; ++a) {
      b.lower[a] = plane(a, slot);
      b.upper[a] = plane(3 + a, slot);
    }
    return b;
  }
};
static_assert(sizeof(WideNode) == 96, "a wide node is 96 bytes: two cache lines");

/// Leaf references: bit 31 set, bits 27-30 the count minus one (1 to 16 triangles), bits 0-26
/// the first primitive slot.
inline constexpr std::uint32_t kWideLeaf = 1u << 31;
inline constexpr std::uint32_t kWideMaxLeafSize = 16;
inline constexpr std::uint32_t kWideMaxSlots = 1u << 27;

inline constexpr bool wide_is_leaf(std::uint32_t ref) {
  return (ref & kWideLeaf) != 0;
}
inline constexpr std::uint32_t wide_leaf_first(std::uint32_t ref) {
  return ref & (kWideMaxSlots - 1);
}
inline constexpr std::uint32_t wide_leaf_count(std::uint32_t ref) {
  return ((ref >> 27) & 15u) + 1;
}
/// Requires 1 <= count <= kWideMaxLeafSize and first + count <= kWideMaxSlots.
inline constexpr std::uint32_t wide_leaf_ref(std::uint32_t first, std::uint32_t count) {
  return kWideLeaf | ((count - 1) << 27) | first;
}

struct WideBvh {
  std::vector<WideNode, HugePageAllocator<WideNode>> nodes;

  bool empty() const { return nodes.empty(); }
  std::size_t bytes() const { return nodes.size() * sizeof(WideNode); }
};

/// Collapses `bvh` greedily: each wide node takes its binary node's children and keeps opening
/// the inner child of largest surface area until it has eight. Leaves are the binary leaves,
/// unchanged, so closest hits through either tree are the same. Throws std::length_error for a
/// tree with more than kWideMaxSlots primitives or a leaf of more than kWideMaxLeafSize.
/// Polls `cancel` (optional) before wide node 0, 4096, 8192, ... and throws Cancelled when it
/// asks to stop.
WideBvh build_wide(const Bvh& bvh, const CancelToken* cancel = nullptr);

}  // namespace sketch
