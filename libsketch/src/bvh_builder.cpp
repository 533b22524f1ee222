#include "sketch/bvh_builder.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

namespace sketch {
namespace {

// Past this depth every builder switches to object-median splits, which halve the node each
// time: that bounds the tree depth (and so the traversal stack) whatever the input.
constexpr std::size_t kMedianFallbackDepth = 32;

bool usable_box(const BBox& b) {
  return !b.empty() && is_finite(b.lower) && is_finite(b.upper);
}

struct Task {
  std::uint32_t node;
  std::uint32_t begin, end;  // range in the reference array
  std::size_t depth;
};

/// Shared frame of both builders: the reference array, the node array and the work stack.
/// `split(begin, end, node_box, depth)` returns the split position in (begin, end), or `end`
/// (or `begin`) to make a leaf.
template <typename SplitFn>
Bvh build_tree(std::span<const BBox> boxes, std::span<const Vec3f> centers, SplitFn&& split) {
  Bvh bvh;
  std::vector<std::uint32_t> refs;
  refs.reserve(boxes.size());
  for (std::uint32_t i = 0; i < boxes.size(); ++i)
    if (usable_box(boxes[i]) && is_finite(centers[i])) refs.push_back(i);
  if (refs.empty()) return bvh;

  bvh.nodes.reserve(refs.size());
  bvh.nodes.emplace_back();
  std::vector<Task> stack{{0, 0, static_cast<std::uint32_t>(refs.size()), 1}};
  while (!stack.empty()) {
    const Task task = stack.back();
    stack.pop_back();
    BBox box;
    for (std::uint32_t i = task.begin; i < task.end; ++i)
      box.grow(boxes[refs[i]]);
    bvh.nodes[task.node].box = box;
    const std::uint32_t mid = split(refs.data(), task.begin, task.end, box, task.depth);
    if (mid <= task.begin || mid >= task.end) {
      bvh.nodes[task.node].first = task.begin;
      bvh.nodes[task.node].count = task.end - task.begin;
      continue;
    }
    const auto left = static_cast<std::uint32_t>(bvh.nodes.size());
    bvh.nodes[task.node].first = left;
    bvh.nodes[task.node].count = 0;
    bvh.nodes.emplace_back();
    bvh.nodes.emplace_back();
    stack.push_back({left + 1, mid, task.end, task.depth + 1});
    stack.push_back({left, task.begin, mid, task.depth + 1});
  }
  bvh.primitive_indices = std::move(refs);
  return bvh;
}

BBox centroid_bounds(const std::uint32_t* refs, std::uint32_t begin, std::uint32_t end,
                     std::span<const Vec3f> centers) {
  BBox cb;
  for (std::uint32_t i = begin; i < end; ++i)
    cb.grow(centers[refs[i]]);
  return cb;
}

/// Object median along the longest axis of the centroid bounds.
std::uint32_t median_split(std::uint32_t* refs, std::uint32_t begin, std::uint32_t end,
                           std::span<const Vec3f> centers) {
  const BBox cb = centroid_bounds(refs, begin, end, centers);
  const int axis = max_dimension(cb.diagonal());
  const std::uint32_t mid = begin + (end - begin) / 2;
  std::nth_element(refs + begin, refs + mid, refs + end, [&](std::uint32_t a, std::uint32_t b) {
    return centers[a][axis] < centers[b][axis];
  });
  return mid;
}

}  // namespace

Bvh build_median(std::span<const BBox> boxes, std::span<const Vec3f> centers,
                 const MedianConfig& config) {
  const auto max_leaf = static_cast<std::uint32_t>(std::max(1, config.max_leaf_size));
  return build_tree(boxes, centers,
                    [&](std::uint32_t* refs, std::uint32_t begin, std::uint32_t end, const BBox&,
                        std::size_t) -> std::uint32_t {
                      if (end - begin <= max_leaf) return end;
                      return median_split(refs, begin, end, centers);
                    });
}

Bvh build_sah(std::span<const BBox> boxes, std::span<const Vec3f> centers,
              const SahConfig& config) {
  const int bins = std::clamp(config.bins, 2, 256);
  const auto max_leaf = static_cast<std::uint32_t>(std::max(1, config.max_leaf_size));
  struct Bin {
    BBox box;
    std::uint32_t count = 0;
  };
  std::vector<Bin> bin(bins);
  std::vector<float> right_cost(bins);

  return build_tree(
      boxes, centers,
      [&](std::uint32_t* refs, std::uint32_t begin, std::uint32_t end, const BBox& node_box,
          std::size_t depth) -> std::uint32_t {
        const std::uint32_t n = end - begin;
        if (n <= 1) return end;
        if (depth >= kMedianFallbackDepth)
          return n <= max_leaf ? end : median_split(refs, begin, end, centers);

        // Find the cheapest of the bins-1 candidate planes on each axis of the centroid bounds.
        const BBox cb = centroid_bounds(refs, begin, end, centers);
        float best_cost = std::numeric_limits<float>::infinity();
        int best_axis = -1, best_plane = 0;
        for (int axis = 0; axis < 3; ++axis) {
          const float extent = cb.upper[axis] - cb.lower[axis];
          if (!(extent > 0)) continue;
          const float scale = static_cast<float>(bins) / extent;
          std::fill(bin.begin(), bin.end(), Bin{});
          for (std::uint32_t i = begin; i < end; ++i) {
            const std::uint32_t r = refs[i];
            const int b =
                std::min(bins - 1, static_cast<int>((centers[r][axis] - cb.lower[axis]) * scale));
            bin[b].box.grow(boxes[r]);
            ++bin[b].count;
          }
          // Sweep from the right: cost of the right side for a plane after bin b-1.
          BBox acc;
          std::uint32_t count = 0;
          for (int b = bins - 1; b > 0; --b) {
            acc.grow(bin[b].box);
            count += bin[b].count;
            right_cost[b] = acc.half_area() * static_cast<float>(count);
          }
          acc = BBox{};
          count = 0;
          for (int b = 0; b < bins - 1; ++b) {
            acc.grow(bin[b].box);
            count += bin[b].count;
            const float cost = acc.half_area() * static_cast<float>(count) + right_cost[b + 1];
            if (cost < best_cost) {
              best_cost = cost;
              best_axis = axis;
              best_plane = b;
            }
          }
        }
        if (best_axis < 0) {
          // All centroids coincide: no plane separates them.
          return n <= max_leaf ? end : begin + n / 2;
        }
        // Compare the split with a leaf, both in units of the node's area.
        const float split_cost =
            config.traversal_cost + config.intersection_cost * best_cost / node_box.half_area();
        const float leaf_cost = config.intersection_cost * static_cast<float>(n);
        if (n <= max_leaf && leaf_cost <= split_cost) return end;

        // Partition around the chosen plane.
        const float extent = cb.upper[best_axis] - cb.lower[best_axis];
        const float scale = static_cast<float>(bins) / extent;
        const float lower = cb.lower[best_axis];
        std::uint32_t* mid = std::partition(refs + begin, refs + end, [&](std::uint32_t r) {
          return std::min(bins - 1, static_cast<int>((centers[r][best_axis] - lower) * scale)) <=
                 best_plane;
        });
        const auto m = static_cast<std::uint32_t>(mid - refs);
        if (m == begin || m == end) return median_split(refs, begin, end, centers);
        return m;
      });
}

}  // namespace sketch
