// An 8-wide BVH collapsed from the binary tree of bvh.h, for SIMD traversal.
//
// Each WideNode holds the boxes of up to eight children in structure-of-arrays form (one row of
// eight floats per box plane) so one ray is tested against all eight boxes at once, and one
// 64-bit reference per child: an inner child's node index, or a leaf's range of primitive slots
// in the binary tree's primitive_indices (the wide tree shares that array; it owns no
// primitives). Empty slots have inverted boxes that no ray enters. nodes[0] is the root.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "sketch/bvh.h"
#include "sketch/huge_page_allocator.h"

namespace sketch {

inline constexpr int kWideArity = 8;

struct alignas(64) WideNode {
  /// bounds[r][slot]: rows 0-2 the lower x, y, z of each child's box, rows 3-5 the upper.
  float bounds[6][kWideArity];
  /// 0: empty slot; leaf: kWideLeaf | count << 32 | first slot; otherwise an inner node index.
  std::uint64_t child[kWideArity];
};
static_assert(sizeof(WideNode) == 256, "a wide node is four cache lines");

inline constexpr std::uint64_t kWideLeaf = std::uint64_t(1) << 63;

inline constexpr bool wide_is_leaf(std::uint64_t ref) {
  return (ref & kWideLeaf) != 0;
}
inline constexpr std::uint32_t wide_leaf_first(std::uint64_t ref) {
  return static_cast<std::uint32_t>(ref);
}
inline constexpr std::uint32_t wide_leaf_count(std::uint64_t ref) {
  return static_cast<std::uint32_t>(ref >> 32) & 0x7fffffffu;
}
inline constexpr std::uint64_t wide_leaf_ref(std::uint32_t first, std::uint32_t count) {
  return kWideLeaf | (std::uint64_t(count) << 32) | first;
}

struct WideBvh {
  std::vector<WideNode, HugePageAllocator<WideNode>> nodes;

  bool empty() const { return nodes.empty(); }
  std::size_t bytes() const { return nodes.size() * sizeof(WideNode); }
};

/// Collapses `bvh` greedily: each wide node takes its binary node's children and keeps opening
/// the inner child of largest surface area until it has eight. Leaves are the binary leaves,
/// unchanged, so closest hits through either tree are the same.
WideBvh build_wide(const Bvh& bvh);

}  // namespace sketch
