#include "sketch/wide_bvh.h"

#include <limits>

namespace sketch {
namespace {

void clear_slot(WideNode& w, int slot) {
  constexpr float inf = std::numeric_limits<float>::infinity();
  for (int a = 0; a < 3; ++a) {
    w.bounds[a][slot] = inf;
    w.bounds[3 + a][slot] = -inf;
  }
  w.child[slot] = 0;
}

void set_slot(WideNode& w, int slot, const BBox& box) {
  for (int a = 0; a < 3; ++a) {
    w.bounds[a][slot] = box.lower[a];
    w.bounds[3 + a][slot] = box.upper[a];
  }
}

struct Collapser {
  const Bvh& bvh;
  WideBvh& out;

  /// Builds the wide node for binary node(s) `roots` (one leaf root, or an inner node's two
  /// children) and returns its index; children are laid out depth first after it.
  std::uint32_t make(std::uint32_t* roots, int count) {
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
    const auto index = static_cast<std::uint32_t>(out.nodes.size());
    out.nodes.emplace_back();
    for (int s = 0; s < kWideArity; ++s)
      clear_slot(out.nodes[index], s);
    for (int s = 0; s < n; ++s) {
      const BvhNode& c = bvh.nodes[open[s]];
      set_slot(out.nodes[index], s, c.box);
      if (c.is_leaf()) {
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

WideBvh build_wide(const Bvh& bvh) {
  WideBvh out;
  if (bvh.nodes.empty()) return out;
  out.nodes.reserve(bvh.nodes.size() / 4 + 1);
  Collapser c{bvh, out};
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
