// SPDX-License-Identifier: BSD-3-Clause
// BVH builders. Like madmann91/bvh v2, builders see only primitive boxes and centres, never
// triangles; both produce the flat layout of bvh.h.
#pragma once

#include <cstdint>
#include <span>

#include "sketch/bvh/bvh.h"
#include "sketch/cancel.h"
#include "sketch/geometry/bbox.h"

namespace sketch {

struct SahConfig {
  /// Number of bins along the split axis for the binned SAH (Wald 2007); more bins approach a
  /// full sweep at a higher build cost.
  int bins = 16;
  /// Leaves never hold more primitives than this; above it a split is forced.
  int max_leaf_size = 8;
  /// Cost of visiting one inner node (box test), in the same unit as intersection_cost.
  float traversal_cost = 1.0f;
  /// Cost of one ray/primitive test.
  float intersection_cost = 1.0f;
  /// Threads for the build (oneTBB): 1 builds serially, 0 uses every available core. The tree
  /// is the same, node for node, whatever the thread count.
  int threads = 1;
};

struct MedianConfig {
  /// Split until a node holds at most this many primitives.
  int max_leaf_size = 4;
};

/// Binned surface-area-heuristic builder: each node tries `bins` bins on every axis of its
/// centroid bounds and keeps the cheapest split, or makes a leaf when that is cheaper.
/// Primitives with empty or non-finite boxes are left out of the tree. Large nodes are binned
/// in parallel and subtrees built in parallel when config.threads != 1.
/// Both builders poll `cancel` (optional) at every node of 4096 primitives or more, from every
/// build thread, and throw Cancelled when it asks to stop.
Bvh build_sah(std::span<const BBox> boxes, std::span<const Vec3f> centers,
              const SahConfig& config = {}, const CancelToken* cancel = nullptr);

/// Object-median builder: split at the median centroid along the longest axis of the centroid
/// bounds. Cheap to build, and the baseline the SAH is compared against.
Bvh build_median(std::span<const BBox> boxes, std::span<const Vec3f> centers,
                 const MedianConfig& config = {}, const CancelToken* cancel = nullptr);

}  // namespace sketch
