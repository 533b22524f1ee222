// Internal: closest-hit traversal of up to eight rays together (a packet), for coherent rays
// such as consecutive samples of a pen stroke. Each node is fetched once for the whole packet,
// and each ray in it is tested against the node's eight boxes with its own bound, so every ray
// visits at least the leaves its single-ray traversal would: the answers are the same, since
// the closest hit does not depend on the visiting order (see MeshBvh::closest_hit).
#pragma once

#include <cstdint>
#include <limits>

#include "wide_traversal.h"

namespace sketch::detail {

inline constexpr int kPacketSize = 8;

/// `leaf(ray_index, ref, bound)` tests one ray against one leaf and returns its new bound;
/// bounds[i] starts as ray i's t_max.
template <typename LeafFn>
void traverse_wide_packet(const WideBvh& bvh, const Ray* rays, const WideRay* wrays, int count,
                          float* bounds, LeafFn&& leaf) {
  if (bvh.nodes.empty() || count <= 0) return;
  struct Entry {
    std::uint64_t ref;
    unsigned rays;  // bit i: ray i entered this child's box
  };
  Entry stack[8 * 64];
  int top = 0;
  stack[top++] = {0, (1u << count) - 1};
  alignas(32) float tn[kWideArity];
  while (top > 0) {
    const Entry e = stack[--top];
    if (wide_is_leaf(e.ref)) {
      for (unsigned m = e.rays; m; m &= m - 1) {
        const int i = __builtin_ctz(m);
        bounds[i] = leaf(i, e.ref, bounds[i]);
      }
      continue;
    }
    const WideNode& node = bvh.nodes[e.ref];
    unsigned child_rays[kWideArity] = {};
    float child_t[kWideArity];
    for (float& t : child_t)
      t = std::numeric_limits<float>::infinity();
    unsigned any = 0;
    for (unsigned m = e.rays; m; m &= m - 1) {
      const int i = __builtin_ctz(m);
      unsigned hit = intersect_children(node, wrays[i], rays[i].t_min, bounds[i], tn);
      any |= hit;
      for (; hit; hit &= hit - 1) {
        const int s = __builtin_ctz(hit);
        child_rays[s] |= 1u << i;
        child_t[s] = tn[s] < child_t[s] ? tn[s] : child_t[s];
      }
    }
    // Push far to near (by the packet's nearest entry) so the nearest child is popped first.
    int order[kWideArity], n = 0;
    for (; any; any &= any - 1) {
      const int s = __builtin_ctz(any);
      int i = n++;
      while (i > 0 && child_t[order[i - 1]] < child_t[s]) {
        order[i] = order[i - 1];
        --i;
      }
      order[i] = s;
    }
    for (int i = 0; i < n; ++i)
      stack[top++] = {node.child[order[i]], child_rays[order[i]]};
  }
}

}  // namespace sketch::detail
