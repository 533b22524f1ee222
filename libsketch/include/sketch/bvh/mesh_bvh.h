// SPDX-License-Identifier: BSD-3-Clause
// A triangle mesh with its BVH: closest-hit and any-hit ray queries.
#pragma once

#include <cstdint>
#include <functional>
#include <limits>
#include <mutex>
#include <optional>
#include <span>
#include <vector>

#include "sketch/bvh/bvh.h"
#include "sketch/bvh/bvh_builder.h"
#include "sketch/bvh/closest_point.h"
#include "sketch/bvh/huge_page_allocator.h"
#include "sketch/bvh/wide_bvh.h"
#include "sketch/cancel.h"
#include "sketch/geometry/ray.h"
#include "sketch/mesh/mesh.h"

namespace sketch {

/// A hit on a mesh: triangle id in mesh order and barycentrics per the DESIGN.md contract.
struct MeshHit {
  float t;
  std::uint32_t triangle;
  float b1;
  float b2;
};

enum class BvhBuilder { sah, median };

/// SAH constants tuned for the 8-wide traversal (docs/performance.md): a leaf's triangles are
/// tested four (SSE) or eight (AVX) at once, so one costs about a quarter of a node visit;
/// leaves up to 8 triangles.
inline SahConfig wide_sah_config() {
  SahConfig c;
  c.intersection_cost = 0.25f;
  c.max_leaf_size = 8;
  return c;
}

struct MeshBvhOptions {
  BvhBuilder builder = BvhBuilder::sah;
  SahConfig sah = wide_sah_config();
  MedianConfig median{};
  /// Threads for the build (oneTBB): 0 uses every available core, 1 builds serially. Overrides
  /// sah.threads. The tree does not depend on it.
  int build_threads = 0;
  /// Keep the binary tree after collapsing it (bvh() otherwise rebuilds it on first use, the
  /// same tree; the queries never need it).
  bool keep_binary_tree = false;
  /// Polled as the build goes (between its stages, its chunks and at every node of 4096
  /// triangles or more, from every build thread): the constructor throws Cancelled when it
  /// asks to stop, and leaves nothing behind. Used by the constructor only (not kept).
  const CancelToken* cancel = nullptr;
};

class MeshBvh {
 public:
  using Options = MeshBvhOptions;

  /// Builds over the usable triangles of `mesh` (see triangle_usable). The mesh must outlive
  /// this object and must not change while it is used.
  explicit MeshBvh(const TriangleMesh& mesh, const Options& options = {});

  /// Closest hit with t in (ray.t_min, ray.t_max): the smallest t, and of hits with equal t the
  /// lowest triangle id, so the answer does not depend on the order the tree is visited in.
  std::optional<MeshHit> closest_hit(const Ray& ray) const;
  /// The same answer as closest_hit(ray), found faster when `hint` names the leaf of a nearby
  /// earlier hit (see StrokeCaster): that leaf is tested first and a hit there bounds the
  /// search. On return `hint` is the leaf of this hit (0 after a miss).
  std::optional<MeshHit> closest_hit(const Ray& ray, std::uint32_t& hint) const;
  /// closest_hit of each ray, in order (out.size() >= rays.size()), faster than one call per
  /// ray: eight rays are traced at once with their traversal steps interleaved, and each step
  /// prefetches the node or leaf its ray visits next, so the cache misses of the eight overlap
  /// instead of each ray waiting on its own chain of dependent loads.
  void closest_hits(std::span<const Ray> rays, std::span<std::optional<MeshHit>> out) const;
  /// closest_hit of each ray, in order (out.size() >= rays.size()), fastest on coherent rays
  /// that leave one origin, such as a stroke's samples: runs of up to 32 consecutive rays with
  /// the same origin and direction signs, within 2 degrees of each other, are traced as one
  /// packet, each node fetched and decoded once for the run, and up to eight packets are traced
  /// at once (a batch of fewer than 256 rays uses fewer). The rays with no such neighbour are
  /// traced together as closest_hits does, or one at a time on a tree small enough to stay in
  /// cache. Any rays are allowed; only the speed depends on the coherence.
  void closest_hits_coherent(std::span<const Ray> rays,
                             std::span<std::optional<MeshHit>> out) const;
  /// True if anything is hit with t in (ray.t_min, ray.t_max).
  bool any_hit(const Ray& ray) const;
  /// Nearest point of the usable triangles to `p` (the mesh's own frame, double), no farther
  /// than `max_distance`: the smallest distance, and of equally near triangles the lowest id,
  /// so the answer does not depend on the tree. Nearest boxes are opened first and boxes
  /// farther than the best point so far are skipped (the wide tree's boxes contain the exact
  /// ones, so none that could hold the answer is). nullopt when nothing is that near.
  /// `accept`, when given, limits the search to the triangles it accepts (say, those facing a
  /// given way).
  std::optional<ClosestPoint> closest_point(
      const Vec3d& p, double max_distance = std::numeric_limits<double>::infinity(),
      const std::function<bool(std::uint32_t)>& accept = {}) const;

  /// The binary tree the wide tree was collapsed from (rebuilt on first use unless
  /// options.keep_binary_tree; thread-safe).
  const Bvh& bvh() const;
  /// The 8-wide tree the queries run on.
  const WideBvh& wide() const { return wide_; }
  const TriangleMesh& mesh() const { return *mesh_; }
  BvhStats stats() const;
  /// Bytes of the acceleration structure: wide nodes, vertices and triangle ids in leaf order,
  /// and the binary tree while it is kept. The mesh's own arrays are not counted.
  std::size_t memory_bytes() const;
  /// Bytes the queries read: the wide nodes and the leaf blocks.
  std::size_t query_bytes() const;
  /// Below this many query bytes the tree stays in cache from ray to ray, and
  /// closest_hits_coherent traces rays with no packet neighbour one at a time, which is then
  /// faster than interleaving them: bunny00 (3.3 MB in the bench's MB column) cast random rays
  /// at 1.07 times Embree one at a time and 0.87 in the stream, the dragon (37.7 MB) at 1.10 and
  /// 1.33 (docs/performance.md).
  static constexpr std::size_t kStreamWorthBytes = std::size_t(8) << 20;

 private:
  const TriangleMesh* mesh_;
  Options options_;
  WideBvh wide_;
  /// Each leaf's vertices structure-of-arrays, then its triangle ids (see
  /// src/bvh/leaf_intersect.h).
  std::vector<float, UninitializedHugePageAllocator<float>> leaves_;
  std::size_t slots_ = 0;  ///< primitive slots: triangles in the leaves
  /// Bit k set: a leaf starts at slot k (the leaves tile the slots), to tell real leaf
  /// references from anything else a caller passes as a hint.
  std::vector<std::uint64_t> leaf_starts_;
  bool is_leaf(std::uint32_t ref) const;
  mutable std::once_flag binary_once_;
  mutable Bvh bvh_;
};

/// closest_point by testing every usable triangle: the reference in tests.
std::optional<ClosestPoint> closest_point_brute_force(
    const TriangleMesh& mesh, const Vec3d& p,
    double max_distance = std::numeric_limits<double>::infinity(),
    const std::function<bool(std::uint32_t)>& accept = {});

/// Closest hit by testing every triangle: the ground truth the BVH is checked against (same
/// tie rule as MeshBvh::closest_hit).
std::optional<MeshHit> closest_hit_brute_force(const TriangleMesh& mesh, const Ray& ray);

}  // namespace sketch
