// SPDX-License-Identifier: BSD-3-Clause
// MeshBvh's build and bookkeeping, compiled for baseline x86-64: the constructor checks the CPU
// (simd_support.h) before it builds anything; the queries are in mesh_bvh_queries.cpp.
#include "sketch/bvh/mesh_bvh.h"

#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <stdexcept>
#include <vector>

#include "leaf_intersect.h"
#include "prim_ref.h"
#include "simd_support.h"
#include "sketch/geometry/triangle.h"

namespace sketch {
namespace {

/// Runs `f` with the build's thread count: serially (1), on every core (0), or in an arena.
template <typename F>
void with_threads(int threads, F&& f) {
  if (threads == 1 || threads <= 0)
    f();
  else
    tbb::task_arena(threads).execute(f);
}

Bvh build_for(const TriangleMesh& mesh, const MeshBvh::Options& options) {
  const std::size_t n = mesh.triangle_count();
  // References straight from the mesh; unusable triangles (see triangle_usable) stay out.
  // Allocated uninitialised (see PrimRefs): `prepare` writes every one, polling as it goes.
  constexpr std::uint32_t kSkip = ~0u;
  detail::PrimRefs refs(n);
  auto prepare = [&](std::size_t begin, std::size_t end) {
    for (std::size_t k = begin; k < end; ++k) {
      detail::PrimRef& r = refs[k];
      if (!triangle_usable(mesh, k)) {
        r.index = kSkip;
        continue;
      }
      r.box = mesh.triangle_bounds(k);
      r.center = r.box.center();
      r.index = static_cast<std::uint32_t>(k);
    }
  };
  const int threads = options.build_threads;
  const CancelToken* cancel = options.cancel;
  with_threads(threads, [&] {
    if (threads == 1 || n < 65536) {
      for (std::size_t begin = 0; begin < n; begin += 65536) {
        throw_if_cancelled(cancel);
        prepare(begin, std::min(n, begin + 65536));
      }
      return;
    }
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 8192),
                      [&](const tbb::blocked_range<std::size_t>& r) {
                        throw_if_cancelled(cancel);
                        prepare(r.begin(), r.end());
                      });
  });
  refs.erase(std::remove_if(refs.begin(), refs.end(),
                            [](const detail::PrimRef& r) { return r.index == kSkip; }),
             refs.end());
  if (options.builder == BvhBuilder::median)
    return detail::build_median_refs(std::move(refs), options.median, cancel);
  SahConfig sah = options.sah;
  sah.threads = threads;
  return detail::build_sah_refs(std::move(refs), sah, cancel);
}

/// Lays out each leaf's vertices structure-of-arrays and its triangle ids (leaf_intersect.h).
/// Each leaf belongs to one node, so nodes can be filled in parallel (`threads` as for the build).
/// Polls `cancel` every 65536 triangles serially, at every range of nodes in parallel.
std::vector<float, UninitializedHugePageAllocator<float>> leaf_data(
    const TriangleMesh& mesh, const WideBvh& wide, const decltype(Bvh::primitive_indices)& ids,
    int threads, const CancelToken* cancel) {
  // Allocated, not zero-filled (160 MB for 4M triangles: 0.3 s with no poll): the leaves tile
  // the slots, so `fill` writes every word but the tail padding, zeroed here.
  std::vector<float, UninitializedHugePageAllocator<float>> out(detail::kLeafWords * ids.size() +
                                                                detail::kLeafTailPadding);
  std::fill(out.end() - detail::kLeafTailPadding, out.end(), 0.0f);
  auto fill = [&](std::size_t begin, std::size_t end) {
    CancelPoll poll(cancel);
    for (std::size_t n = begin; n < end; ++n) {
      const WideNode& node = wide.nodes[n];
      for (int slot = 0; slot < kWideArity; ++slot) {
        const std::uint32_t ref = node.child[slot];
        if (!(node.valid >> slot & 1) || !wide_is_leaf(ref)) continue;
        const std::uint32_t first = wide_leaf_first(ref), count = wide_leaf_count(ref);
        float* base = out.data() + std::size_t(detail::kLeafWords) * first;
        for (std::uint32_t i = 0; i < count; ++i) {
          poll.tick();
          const auto& t = mesh.triangles[ids[first + i]];
          for (int j = 0; j < 3; ++j)
            for (int a = 0; a < 3; ++a)
              base[(3 * j + a) * count + i] = mesh.positions[t[j]][a];
          detail::set_leaf_triangle_id(base, count, i, ids[first + i]);
        }
      }
    }
  };
  with_threads(threads, [&] {
    if (threads == 1 || wide.nodes.size() < 4096) {
      fill(0, wide.nodes.size());
      return;
    }
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, wide.nodes.size(), 1024),
                      [&](const tbb::blocked_range<std::size_t>& r) {
                        throw_if_cancelled(cancel);
                        fill(r.begin(), r.end());
                      });
  });
  return out;
}

}  // namespace

MeshBvh::MeshBvh(const TriangleMesh& mesh, const Options& options)
    : mesh_(&mesh), options_(options) {
  // Before anything else: the queries of this object run SIMD kernels (mesh_bvh_queries.cpp).
  detail::require_simd_support();
  options_.cancel = nullptr;  // the token is for this build: bvh() may rebuild much later
  throw_if_cancelled(options.cancel);
  Bvh binary = build_for(mesh, options);
  throw_if_cancelled(options.cancel);
  wide_ = build_wide(binary, options.cancel);
  throw_if_cancelled(options.cancel);
  leaves_ = leaf_data(mesh, wide_, binary.primitive_indices, options.build_threads, options.cancel);
  throw_if_cancelled(options.cancel);
  slots_ = binary.primitive_indices.size();
  leaf_starts_.assign(slots_ / 64 + 1, 0);
  for (const WideNode& node : wide_.nodes)
    for (int slot = 0; slot < kWideArity; ++slot)
      if ((node.valid >> slot & 1) && wide_is_leaf(node.child[slot])) {
        const std::uint32_t first = wide_leaf_first(node.child[slot]);
        leaf_starts_[first / 64] |= std::uint64_t(1) << (first % 64);
      }
  if (options.keep_binary_tree) {
    bvh_ = std::move(binary);
    std::call_once(binary_once_, [] {});
  }
}

const Bvh& MeshBvh::bvh() const {
  std::call_once(binary_once_, [this] { bvh_ = build_for(*mesh_, options_); });
  return bvh_;
}

BvhStats MeshBvh::stats() const {
  if (options_.builder == BvhBuilder::sah)
    return bvh().stats(options_.sah.traversal_cost, options_.sah.intersection_cost);
  return bvh().stats();
}

std::size_t MeshBvh::query_bytes() const {
  return wide_.nodes.size() * sizeof(WideNode) + leaves_.size() * sizeof(float);
}

std::size_t MeshBvh::memory_bytes() const {
  return bvh_.nodes.capacity() * sizeof(BvhNode) +
         bvh_.primitive_indices.capacity() * sizeof(std::uint32_t) +
         wide_.nodes.capacity() * sizeof(WideNode) + leaves_.capacity() * sizeof(float) +
         leaf_starts_.capacity() * sizeof(std::uint64_t);
}

std::optional<MeshHit> closest_hit_brute_force(const TriangleMesh& mesh, const Ray& ray) {
  const WatertightRay wr(ray);
  std::optional<MeshHit> best;
  for (std::uint32_t k = 0; k < mesh.triangle_count(); ++k) {
    if (!triangle_usable(mesh, k)) continue;
    const auto& t = mesh.triangles[k];
    TriangleHit h;
    // In id order, so a strictly smaller t is needed to replace: the lowest id wins ties.
    if (detail::watertight(wr, mesh.positions[t[0]], mesh.positions[t[1]], mesh.positions[t[2]],
                           ray.t_min, ray.t_max, h) &&
        (!best || h.t < best->t))
      best = MeshHit{h.t, k, h.b1, h.b2};
  }
  return best;
}

}  // namespace sketch
