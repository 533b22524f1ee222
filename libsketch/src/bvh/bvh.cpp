// SPDX-License-Identifier: BSD-3-Clause
#include "sketch/bvh/bvh.h"

#include <algorithm>
#include <utility>

namespace sketch {

BvhStats Bvh::stats(float traversal_cost, float intersection_cost) const {
  BvhStats s;
  s.nodes = nodes.size();
  s.bytes = nodes.size() * sizeof(BvhNode) + primitive_indices.size() * sizeof(std::uint32_t);
  if (nodes.empty()) return s;
  const double root_area = nodes[0].box.half_area();
  std::vector<std::pair<std::uint32_t, std::size_t>> stack{{0, 1}};
  while (!stack.empty()) {
    const auto [i, depth] = stack.back();
    stack.pop_back();
    const BvhNode& n = nodes[i];
    const double rel = root_area > 0 ? n.box.half_area() / root_area : 1.0;
    s.depth = std::max(s.depth, depth);
    if (n.is_leaf()) {
      ++s.leaves;
      s.max_leaf_size = std::max<std::size_t>(s.max_leaf_size, n.count);
      s.sah_cost += rel * intersection_cost * n.count;
    } else {
      s.sah_cost += rel * traversal_cost;
      stack.push_back({n.first, depth + 1});
      stack.push_back({n.first + 1, depth + 1});
    }
  }
  return s;
}

}  // namespace sketch
