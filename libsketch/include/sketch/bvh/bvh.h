// SPDX-License-Identifier: BSD-3-Clause
// A bounding volume hierarchy in one flat array, and its traversal.
//
// Layout: nodes[0] is the root. An inner node's children are nodes[first] and nodes[first + 1]
// (siblings are adjacent, so one index serves both). A leaf's primitives are
// primitive_indices[first .. first + count). Each node is 32 bytes: two corners (24) and two
// 32-bit words; count == 0 marks an inner node. Builders produce this layout; traversal never
// sees triangles, only boxes and a leaf callback that owns the primitives.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "sketch/bvh/huge_page_allocator.h"
#include "sketch/geometry/bbox.h"

namespace sketch {

struct BvhNode {
  BBox box;
  std::uint32_t first = 0;  ///< inner: index of the left child; leaf: first primitive slot
  std::uint32_t count = 0;  ///< primitives in the leaf; 0 for an inner node
  bool is_leaf() const { return count != 0; }
};
static_assert(sizeof(BvhNode) == 32, "a node must stay 32 bytes");

struct BvhStats {
  std::size_t nodes = 0;
  std::size_t leaves = 0;
  std::size_t depth = 0;  ///< longest root-to-leaf path, root alone = 1
  std::size_t max_leaf_size = 0;
  double sah_cost = 0;    ///< expected cost per ray, with the builder's cost constants
  std::size_t bytes = 0;  ///< nodes plus the primitive index array
};

struct Bvh {
  // Huge-page backed when large (huge_page_allocator.h): the build writes them once, fast.
  std::vector<BvhNode, HugePageAllocator<BvhNode>> nodes;
  std::vector<std::uint32_t, HugePageAllocator<std::uint32_t>> primitive_indices;

  bool empty() const { return nodes.empty(); }
  /// Statistics; sah_cost uses the given traversal and intersection costs.
  BvhStats stats(float traversal_cost = 1.0f, float intersection_cost = 1.0f) const;
};

/// Closest-hit traversal, near child first, pruning with the current closest t.
/// `leaf(first, count, t_max)` tests primitive slots [first, first+count) and returns the new
/// closest t (t_max unchanged when nothing closer was hit).
template <typename LeafFn>
float traverse_closest(const Bvh& bvh, const Ray& ray, LeafFn&& leaf) {
  float t_max = ray.t_max;
  if (bvh.nodes.empty()) return t_max;
  const SlabRay slab(ray);
  float t_entry;
  if (!slab_test(bvh.nodes[0].box, slab, ray.t_min, t_max, t_entry)) return t_max;
  struct Entry {
    std::uint32_t node;
    float t;
  };
  Entry stack[64];
  int top = 0;
  stack[top++] = {0, t_entry};
  while (top > 0) {
    const Entry e = stack[--top];
    if (e.t > t_max) continue;  // a closer hit was found since this node was pushed
    const BvhNode& n = bvh.nodes[e.node];
    if (n.is_leaf()) {
      t_max = leaf(n.first, n.count, t_max);
      continue;
    }
    float t0, t1;
    const bool h0 = slab_test(bvh.nodes[n.first].box, slab, ray.t_min, t_max, t0);
    const bool h1 = slab_test(bvh.nodes[n.first + 1].box, slab, ray.t_min, t_max, t1);
    if (h0 && h1) {
      // Push the far child first so the near one is popped next.
      if (t0 <= t1) {
        stack[top++] = {n.first + 1, t1};
        stack[top++] = {n.first, t0};
      } else {
        stack[top++] = {n.first, t0};
        stack[top++] = {n.first + 1, t1};
      }
    } else if (h0) {
      stack[top++] = {n.first, t0};
    } else if (h1) {
      stack[top++] = {n.first + 1, t1};
    }
  }
  return t_max;
}

/// Any-hit traversal: stops at the first leaf whose callback returns true.
template <typename LeafFn>
bool traverse_any(const Bvh& bvh, const Ray& ray, LeafFn&& leaf) {
  if (bvh.nodes.empty()) return false;
  const SlabRay slab(ray);
  float t_entry;
  if (!slab_test(bvh.nodes[0].box, slab, ray.t_min, ray.t_max, t_entry)) return false;
  std::uint32_t stack[64];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const BvhNode& n = bvh.nodes[stack[--top]];
    if (n.is_leaf()) {
      if (leaf(n.first, n.count)) return true;
      continue;
    }
    for (std::uint32_t c = n.first; c < n.first + 2; ++c)
      if (slab_test(bvh.nodes[c].box, slab, ray.t_min, ray.t_max, t_entry)) stack[top++] = c;
  }
  return false;
}

}  // namespace sketch
