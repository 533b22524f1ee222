// SPDX-License-Identifier: BSD-3-Clause
#include "sketch/bvh/bvh_builder.h"

#include "build_bounds.h"
#include "prim_ref.h"
#include "sah_bins.h"

#include <tbb/parallel_for.h>
#include <tbb/parallel_invoke.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <memory>
#include <vector>

namespace sketch {
namespace detail {
namespace {

// Past this depth every builder switches to object-median splits, which halve the node each
// time: that bounds the tree depth (and so the traversal stack) whatever the input.
constexpr std::size_t kMedianFallbackDepth = 32;
// Subtrees at least this big are built as parallel tasks; nodes at least kParallelScan big
// compute their bounds and bins in parallel chunks.
constexpr std::uint32_t kParallelSubtree = 4096;
constexpr std::uint32_t kParallelScan = 65536;
constexpr int kScanChunks = 16;
// Nodes at least this big poll the cancel token before they are split: the work between two
// polls is then a subtree below it or one node's binning, a few milliseconds at most.
constexpr std::uint32_t kCancelPollNode = 4096;
// The serial loops over all primitives or nodes (the references at the start, the copies of
// the finished tree at the end) poll once every this many items: about a millisecond each.
constexpr std::size_t kCancelPollItems = 65536;

bool usable_box(const BBox& b) {
  return !b.empty() && is_finite(b.lower) && is_finite(b.upper);
}

}  // namespace

namespace {

/// make_refs, polling `cancel` as it goes.
PrimRefs polled_refs(std::span<const BBox> boxes, std::span<const Vec3f> centers,
                     const CancelToken* cancel) {
  PrimRefs refs;
  refs.reserve(boxes.size());
  for (std::uint32_t i = 0; i < boxes.size(); ++i) {
    if (i % kCancelPollItems == 0) throw_if_cancelled(cancel);
    if (usable_box(boxes[i]) && is_finite(centers[i])) refs.push_back({boxes[i], centers[i], i});
  }
  return refs;
}

}  // namespace

PrimRefs make_refs(std::span<const BBox> boxes, std::span<const Vec3f> centers) {
  return polled_refs(boxes, centers, nullptr);
}

namespace {

/// Splits [begin, end) into kScanChunks pieces, runs `body(b, e, chunk)` on each (in parallel
/// when `parallel`), for results merged in chunk order: the same answer at any thread count.
template <typename Body>
void for_chunks(std::uint32_t begin, std::uint32_t end, bool parallel, Body&& body) {
  const std::uint32_t n = end - begin;
  auto run = [&](int c) {
    body(begin + std::uint32_t(std::uint64_t(n) * c / kScanChunks),
         begin + std::uint32_t(std::uint64_t(n) * (c + 1) / kScanChunks), c);
  };
  if (parallel)
    tbb::parallel_for(0, kScanChunks, run);
  else
    for (int c = 0; c < kScanChunks; ++c)
      run(c);
}

/// A split decision: refs[begin, mid) and [mid, end) become the children (mid at begin or end:
/// a leaf), with their bounds when the decision computed them on the way.
struct Split {
  Split(std::uint32_t m) : mid(m) {}  // NOLINT(google-explicit-constructor): a bare mid
  Split(std::uint32_t m, const Bounds& left, const Bounds& right)
      : mid(m), sides_known(true), sides{left, right} {}
  std::uint32_t mid;
  bool sides_known = false;
  Bounds sides[2];
};

class Builder {
 public:
  using Nodes = decltype(Bvh::nodes);

  template <typename Decide>
  Builder(PrimRefs& refs, bool parallel, const CancelToken* cancel, Decide&& decide)
      : refs_(refs), parallel_(parallel), cancel_(cancel), decide_(decide) {}

  /// Builds the subtree over refs_[begin, end) whose root is out[root]; its other nodes are
  /// appended to `out` depth first (left subtree, then right), as a serial stack build would.
  void build(Nodes& out, std::uint32_t root, std::uint32_t begin, std::uint32_t end,
             std::size_t depth) {
    build(out, root, begin, end, depth, bounds(begin, end));
  }

 private:
  /// build() given the bounds of refs_[begin, end).
  void build(Nodes& out, std::uint32_t root, std::uint32_t begin, std::uint32_t end,
             std::size_t depth, const Bounds& b) {
    // From a parallel task, the exception cancels the other tasks of the build and reaches the
    // caller of build_tree through oneTBB; everything built so far is in vectors, freed then.
    if (end - begin >= kCancelPollNode) throw_if_cancelled(cancel_);
    out[root].box = b.box;
    Split split =
        decide_(refs_.data(), begin, end, b, depth, parallel_ && end - begin >= kParallelScan);
    const std::uint32_t mid = split.mid;
    Bounds* sides = split.sides;
    if (mid <= begin || mid >= end) {
      out[root].first = begin;
      out[root].count = end - begin;
      return;
    }
    const auto left = static_cast<std::uint32_t>(out.size());
    out[root].first = left;
    out[root].count = 0;
    out.emplace_back();
    out.emplace_back();
    if (!split.sides_known) {
      sides[0] = bounds(begin, mid);
      sides[1] = bounds(mid, end);
    }
    if (!parallel_ || end - begin < kParallelSubtree) {
      build(out, left, begin, mid, depth + 1, sides[0]);
      build(out, left + 1, mid, end, depth + 1, sides[1]);
      return;
    }
    // Each side into its own array, then appended in order with inner indices shifted.
    Nodes l(1), r(1);
    tbb::parallel_invoke([&] { build(l, 0, begin, mid, depth + 1, sides[0]); },
                         [&] { build(r, 0, mid, end, depth + 1, sides[1]); });
    out.reserve(out.size() + l.size() + r.size() - 2);
    append(out, left, l);
    append(out, left + 1, r);
  }

  /// Appends `part` (a subtree built on its own, root first) to `out` with its inner indices
  /// shifted, its root into out[slot]. The subtrees near the root hold nearly the whole tree:
  /// the copy polls the token as it goes.
  void append(Nodes& out, std::uint32_t slot, Nodes& part) const {
    const auto base = static_cast<std::uint32_t>(out.size());
    for (std::size_t begin = 0; begin < part.size(); begin += kCancelPollItems) {
      throw_if_cancelled(cancel_);
      const std::size_t end = std::min(part.size(), begin + kCancelPollItems);
      for (std::size_t i = begin; i < end; ++i)
        if (!part[i].is_leaf()) part[i].first = base + part[i].first - 1;  // 1 lands on `base`
      out.insert(out.end(), part.begin() + std::max<std::size_t>(begin, 1), part.begin() + end);
    }
    out[slot] = part[0];
  }

  Bounds bounds(std::uint32_t begin, std::uint32_t end) const {
    if (end - begin < kParallelScan) {
      BoundsAccumulator b;
      for (std::uint32_t i = begin; i < end; ++i)
        b.add(refs_[i]);
      return b.bounds();
    }
    std::array<Bounds, kScanChunks> part;
    for_chunks(begin, end, parallel_, [&](std::uint32_t b, std::uint32_t e, int c) {
      BoundsAccumulator acc;
      for (std::uint32_t i = b; i < e; ++i)
        acc.add(refs_[i]);
      part[c] = acc.bounds();
    });
    Bounds all;
    for (const Bounds& p : part)
      all.grow(p);
    return all;
  }

  PrimRefs& refs_;
  bool parallel_;
  const CancelToken* cancel_;
  // (refs, begin, end, bounds, depth, parallel) -> the split.
  std::function<Split(PrimRef*, std::uint32_t, std::uint32_t, const Bounds&, std::size_t, bool)>
      decide_;
};

template <typename Decide>
Bvh build_tree(PrimRefs refs, int threads, const CancelToken* cancel, Decide&& decide) {
  Bvh bvh;
  if (refs.empty()) return bvh;
  auto run = [&](bool parallel) {
    bvh.nodes.reserve(parallel ? 1 : refs.size());
    bvh.nodes.emplace_back();
    Builder builder(refs, parallel, cancel, decide);
    builder.build(bvh.nodes, 0, 0, static_cast<std::uint32_t>(refs.size()), 1);
  };
  if (threads == 1) {
    run(false);
  } else if (threads <= 0) {
    run(true);
  } else {
    tbb::task_arena arena(threads);
    arena.execute([&] { run(true); });
  }
  // The final copies, polling as they go: the nodes into an array of their size (what
  // shrink_to_fit would do in one go), the primitive order out of the references.
  if (bvh.nodes.capacity() > bvh.nodes.size()) {
    decltype(bvh.nodes) fitted;
    fitted.reserve(bvh.nodes.size());
    for (std::size_t begin = 0; begin < bvh.nodes.size(); begin += kCancelPollItems) {
      throw_if_cancelled(cancel);
      const std::size_t end = std::min(bvh.nodes.size(), begin + kCancelPollItems);
      fitted.insert(fitted.end(), bvh.nodes.begin() + begin, bvh.nodes.begin() + end);
    }
    bvh.nodes = std::move(fitted);
  }
  bvh.primitive_indices.resize(refs.size());
  for (std::size_t begin = 0; begin < refs.size(); begin += kCancelPollItems) {
    throw_if_cancelled(cancel);
    const std::size_t end = std::min(refs.size(), begin + kCancelPollItems);
    for (std::size_t i = begin; i < end; ++i)
      bvh.primitive_indices[i] = refs[i].index;
  }
  return bvh;
}

/// Object median along the longest axis of the centroid bounds.
std::uint32_t median_split(PrimRef* refs, std::uint32_t begin, std::uint32_t end,
                           const BBox& centroids) {
  const int axis = max_dimension(centroids.diagonal());
  const std::uint32_t mid = begin + (end - begin) / 2;
  std::nth_element(refs + begin, refs + mid, refs + end, [&](const PrimRef& a, const PrimRef& b) {
    return a.center[axis] < b.center[axis];
  });
  return mid;
}

/// The binned SAH decision for one node (Wald 2007): all three axes binned in one pass.
Split sah_split(const SahConfig& config, int bins, std::uint32_t max_leaf, PrimRef* refs,
                std::uint32_t begin, std::uint32_t end, const Bounds& b, std::size_t depth,
                bool parallel) {
  const std::uint32_t n = end - begin;
  if (n <= 1) return {end};
  const BBox& cb = b.centroids;
  if (depth >= kMedianFallbackDepth)
    return {n <= max_leaf ? end : median_split(refs, begin, end, cb)};

  float scale[3];
  for (int a = 0; a < 3; ++a) {
    const float extent = cb.upper[a] - cb.lower[a];
    scale[a] = extent > 0 ? static_cast<float>(bins) / extent : 0.0f;
  }
  const float centroid_lower[3] = {cb.lower.x, cb.lower.y, cb.lower.z};
  auto fill = [&](AxisBins& bin, std::uint32_t lo, std::uint32_t hi) {
    bin.fill(refs, lo, hi, centroid_lower, scale, bins);
  };
  AxisBins bin;  // not constructed: reset() initialises the bins in use
  bin.reset(bins);
  if (n < kParallelScan) {
    fill(bin, begin, end);
  } else {
    // Default-initialised (no zeroing of 3 x kMaxBins bins each): reset() sets those in use.
    std::unique_ptr<AxisBins[]> part(new AxisBins[kScanChunks]);
    for_chunks(begin, end, parallel, [&](std::uint32_t lo, std::uint32_t hi, int c) {
      part[c].reset(bins);
      fill(part[c], lo, hi);
    });
    for (int c = 0; c < kScanChunks; ++c)
      bin.merge(part[c], bins);
  }

  // The cheapest of the bins-1 candidate planes on each axis of the centroid bounds.
  float best_cost = std::numeric_limits<float>::infinity();
  int best_axis = -1, best_plane = 0;
  for (int axis = 0; axis < 3; ++axis) {
    if (!(cb.upper[axis] - cb.lower[axis] > 0)) continue;
    const PlaneCost c = bin.cheapest_plane(axis, bins);
    if (c.cost < best_cost) {
      best_cost = c.cost;
      best_axis = axis;
      best_plane = c.plane;
    }
  }
  if (best_axis < 0) return {n <= max_leaf ? end : begin + n / 2};  // all centroids coincide
  // Compare the split with a leaf, both in units of the node's area.
  const float split_cost =
      config.traversal_cost + config.intersection_cost * best_cost / b.box.half_area();
  const float leaf_cost = config.intersection_cost * static_cast<float>(n);
  if (n <= max_leaf && leaf_cost <= split_cost) return {end};

  const float lower = cb.lower[best_axis], s = scale[best_axis];
  BoundsAccumulator left, right;
  const std::uint32_t m = partition_refs(
      refs, begin, end,
      [&](const PrimRef& r) { return bin_of(r.center[best_axis], lower, s, bins) <= best_plane; },
      left, right);
  if (m == begin || m == end) return {median_split(refs, begin, end, cb)};
  return {m, left.bounds(), right.bounds()};
}

}  // namespace

Bvh build_median_refs(PrimRefs refs, const MedianConfig& config, const CancelToken* cancel) {
  const auto max_leaf = static_cast<std::uint32_t>(std::max(1, config.max_leaf_size));
  return build_tree(std::move(refs), 1, cancel,
                    [=](PrimRef* refs, std::uint32_t begin, std::uint32_t end, const Bounds& b,
                        std::size_t, bool) -> Split {
                      if (end - begin <= max_leaf) return {end};
                      return {median_split(refs, begin, end, b.centroids)};
                    });
}

Bvh build_sah_refs(PrimRefs refs, const SahConfig& config, const CancelToken* cancel) {
  const int bins = std::clamp(config.bins, 2, kMaxBins);
  const auto max_leaf = static_cast<std::uint32_t>(std::max(1, config.max_leaf_size));
  return build_tree(std::move(refs), config.threads, cancel,
                    [=](PrimRef* refs, std::uint32_t begin, std::uint32_t end, const Bounds& b,
                        std::size_t depth, bool parallel) {
                      return sah_split(config, bins, max_leaf, refs, begin, end, b, depth,
                                       parallel);
                    });
}

}  // namespace detail

Bvh build_median(std::span<const BBox> boxes, std::span<const Vec3f> centers,
                 const MedianConfig& config, const CancelToken* cancel) {
  return detail::build_median_refs(detail::polled_refs(boxes, centers, cancel), config, cancel);
}

Bvh build_sah(std::span<const BBox> boxes, std::span<const Vec3f> centers, const SahConfig& config,
              const CancelToken* cancel) {
  return detail::build_sah_refs(detail::polled_refs(boxes, centers, cancel), config, cancel);
}

}  // namespace sketch
