// SPDX-License-Identifier: BSD-3-Clause
#include "sketch/bvh/wide_bvh.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace sketch {
namespace {

/// Quantizes the children's boxes on one axis: the grid starts at the lowest lower plane, its
/// spacing is the smallest power of two whose 255 steps reach the highest upper plane, and each
/// plane is rounded outward until its decoded value is on the right side of the exact one.
void quantize_axis(WideNode& w, int axis, const BBox* boxes, int n) {
  float lo = boxes[0].lower[axis], hi = boxes[0].upper[axis];
  for (int s = 1; s < n; ++s) {
    lo = std::min(lo, boxes[s].lower[axis]);
    hi = std::max(hi, boxes[s].upper[axis]);
  }
  w.origin[axis] = lo;
  const double extent = double(hi) - double(lo);
  int e = 1;  // the smallest normal spacing, for a flat extent
  if (extent > 0) e = std::clamp(int(std::ceil(std::log2(extent / 255.0))) + 127, 1, 254);
  while (e < 254 && WideNode::decode(lo, 255, WideNode::spacing_of(e)) < hi)
    ++e;
  w.exponent[axis] = static_cast<std::uint8_t>(e);
  const float sp = WideNode::spacing_of(e);
  for (int s = 0; s < n; ++s) {
    const double lower_steps = (double(boxes[s].lower[axis]) - double(lo)) / double(sp);
    int ql = std::clamp(int(std::floor(lower_steps)), 0, 255);
    while (ql > 0 && WideNode::decode(lo, ql, sp) > boxes[s].lower[axis])
      --ql;
    const double upper_steps = (double(boxes[s].upper[axis]) - double(lo)) / double(sp);
    int qu = std::clamp(int(std::ceil(upper_steps)), 0, 255);
    while (qu < 255 && WideNode::decode(lo, qu, sp) < boxes[s].upper[axis])
      ++qu;
    w.q[axis][s] = static_cast<std::uint8_t>(ql);
    w.q[3 + axis][s] = static_cast<std::uint8_t>(qu);
  }
}

/// A node over `n` children with these exact boxes (n >= 1); the references are set by the
/// caller.
WideNode quantized_node(const BBox* boxes, int n) {
  WideNode w{};
  for (int a = 0; a < 3; ++a)
    quantize_axis(w, a, boxes, n);
  w.valid = static_cast<std::uint8_t>((1u << n) - 1);
  return w;
}

// The collapse polls the cancel token once every this many wide nodes (a few milliseconds).
constexpr std::size_t kCancelPollNodes = 4096;

struct Collapser {
  const Bvh& bvh;
  WideBvh& out;
  const CancelToken* cancel;

  /// Builds the wide node for binary node(s) `roots` (one leaf root, or an inner node's two
  /// children) and returns its index; children are laid out depth first after it.
  std::uint32_t make(std::uint32_t* roots, int count) {
    if (out.nodes.size() % kCancelPollNodes == 0) throw_if_cancelled(cancel);
    std::uint32_t open[kWideArity];
    int n = 0;
    for (int i = 0; i < count; ++i)
      open[n++] = roots[i];
    while (n < kWideArity) {
      int best = -1;
      float best_area = -1;
      for (int i = 0; i < n; ++i) {
        const BvhNode& c = bvh.nodes[open[i]];
        if (c.is_leaf()) continue;
        const float area = c.box.half_area();
        if (area > best_area) {
          best_area = area;
          best = i;
        }
      }
      if (best < 0) break;
      const std::uint32_t first = bvh.nodes[open[best]].first;
      open[best] = first;
      open[n++] = first + 1;
    }
    BBox boxes[kWideArity];
    for (int s = 0; s < n; ++s)
      boxes[s] = bvh.nodes[open[s]].box;
    const auto index = static_cast<std::uint32_t>(out.nodes.size());
    out.nodes.push_back(quantized_node(boxes, n));
    for (int s = 0; s < n; ++s) {
      const BvhNode& c = bvh.nodes[open[s]];
      if (c.is_leaf()) {
        if (c.count > kWideMaxLeafSize)
          throw std::length_error("build_wide: a leaf holds " + std::to_string(c.count) +
                                  " primitives; wide leaves hold 1 to " +
                                  std::to_string(kWideMaxLeafSize));
        out.nodes[index].child[s] = wide_leaf_ref(c.first, c.count);
      } else {
        std::uint32_t kids[2] = {c.first, c.first + 1};
        const std::uint32_t w = make(kids, 2);  // may reallocate: index, not reference
        out.nodes[index].child[s] = w;
      }
    }
    return index;
  }
};

}  // namespace

WideBvh build_wide(const Bvh& bvh, const CancelToken* cancel) {
  WideBvh out;
  if (bvh.nodes.empty()) return out;
  if (bvh.primitive_indices.size() > kWideMaxSlots)
    throw std::length_error("build_wide: " + std::to_string(bvh.primitive_indices.size()) +
                            " primitives; a wide BVH holds at most " +
                            std::to_string(kWideMaxSlots));
  out.nodes.reserve(bvh.nodes.size() / 4 + 1);
  Collapser c{bvh, out, cancel};
  if (bvh.nodes[0].is_leaf()) {
    std::uint32_t root = 0;
    c.make(&root, 1);
  } else {
    std::uint32_t kids[2] = {bvh.nodes[0].first, bvh.nodes[0].first + 1};
    c.make(kids, 2);
  }
  out.nodes.shrink_to_fit();
  return out;
}

}  // namespace sketch
