#include "sketch/bvh/mesh_bvh.h"

#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <new>
#include <stdexcept>
#include <vector>

#include "leaf_intersect.h"
#include "packet_traversal.h"
#include "prim_ref.h"
#include "sketch/geometry/triangle.h"
#include "wide_traversal.h"

namespace sketch {
namespace {

void check_cpu() {
#if defined(__AVX2__)
  if (!__builtin_cpu_supports("avx2"))
    throw std::runtime_error("libsketch was built with SKETCH_SIMD=avx2 but this CPU has no AVX2");
#endif
}

/// Runs `f` with the build's thread count: serially (1), on every core (0), or in an arena.
template <typename F>
void with_threads(int threads, F&& f) {
  if (threads == 1 || threads <= 0)
    f();
  else
    tbb::task_arena(threads).execute(f);
}

Bvh build_for(const TriangleMesh& mesh, const MeshBvh::Options& options) {
  check_cpu();
  const std::size_t n = mesh.triangle_count();
  // References straight from the mesh; unusable triangles (see triangle_usable) stay out.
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

/// The closest hit so far, ordered by (t, triangle id).
struct Closest {
  MeshHit hit{0, 0, 0, 0};
  std::uint32_t leaf = 0;
  bool found = false;

  bool improves(float t, std::uint32_t k) const {
    return !found || t < hit.t || (t == hit.t && k < hit.triangle);
  }
};

/// Tests the triangles of one leaf, detail::kLeafLanes at a time, keeps the best hit; returns the
/// new pruning bound.
struct LeafTester {
  const float* vertices;
  detail::LeafRay lr;
  float t_min;
  float t_max;
  Closest best;

  LeafTester(const float* v, const Ray& ray)
      : vertices(v), lr(WatertightRay(ray)), t_min(ray.t_min), t_max(ray.t_max) {}

  float operator()(std::uint32_t ref, float bound) {
    const std::uint32_t first = wide_leaf_first(ref);
    const std::uint32_t count = wide_leaf_count(ref);
    const float* base = vertices + std::size_t(detail::kLeafWords) * first;
    for (std::uint32_t g = 0; g < count; g += detail::kLeafLanes) {
      const int lanes = static_cast<int>(std::min<std::uint32_t>(count - g, detail::kLeafLanes));
      detail::LeafHits h;
      unsigned mask = detail::intersect_leaf(lr, base, count, g, lanes, t_min, bound, h);
      while (mask) {
        const int i = __builtin_ctz(mask);
        mask &= mask - 1;
        const std::uint32_t k = detail::leaf_triangle_id(base, count, g + i);
        if (!best.improves(h.t[i], k)) continue;
        best.hit = {h.t[i], k, h.b1[i], h.b2[i]};
        best.leaf = ref;
        best.found = true;
      }
      if (best.found) bound = detail::prune_bound(best.hit.t, t_max);
    }
    return bound;
  }
};

/// Starts loading a leaf's vertices and triangle ids.
void prefetch_leaf(const float* vertices, std::uint32_t ref) {
  const std::uint32_t first = wide_leaf_first(ref), count = wide_leaf_count(ref);
  const char* begin =
      reinterpret_cast<const char*>(vertices + std::size_t(detail::kLeafWords) * first);
  const char* end =
      reinterpret_cast<const char*>(vertices + std::size_t(detail::kLeafWords) * (first + count));
  for (const char* p = begin; p < end; p += 64)
    _mm_prefetch(p, _MM_HINT_T0);
  _mm_prefetch(reinterpret_cast<const char*>(end - 1), _MM_HINT_T0);
}

/// Lays out each leaf's vertices structure-of-arrays and its triangle ids (leaf_intersect.h).
/// Each leaf belongs to one node, so nodes can be filled in parallel (`threads` as for the build).
std::vector<float, HugePageAllocator<float>> leaf_data(const TriangleMesh& mesh,
                                                       const WideBvh& wide,
                                                       const decltype(Bvh::primitive_indices)& ids,
                                                       int threads) {
  std::vector<float, HugePageAllocator<float>> out(
      detail::kLeafWords * ids.size() + detail::kLeafTailPadding, 0.0f);
  auto fill = [&](std::size_t begin, std::size_t end) {
    for (std::size_t n = begin; n < end; ++n) {
      const WideNode& node = wide.nodes[n];
      for (int slot = 0; slot < kWideArity; ++slot) {
        const std::uint32_t ref = node.child[slot];
        if (!(node.valid >> slot & 1) || !wide_is_leaf(ref)) continue;
        const std::uint32_t first = wide_leaf_first(ref), count = wide_leaf_count(ref);
        float* base = out.data() + std::size_t(detail::kLeafWords) * first;
        for (std::uint32_t i = 0; i < count; ++i) {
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
                      [&](const tbb::blocked_range<std::size_t>& r) { fill(r.begin(), r.end()); });
  });
  return out;
}

}  // namespace

MeshBvh::MeshBvh(const TriangleMesh& mesh, const Options& options)
    : mesh_(&mesh), options_(options) {
  options_.cancel = nullptr;  // the token is for this build: bvh() may rebuild much later
  throw_if_cancelled(options.cancel);
  Bvh binary = build_for(mesh, options);
  throw_if_cancelled(options.cancel);
  wide_ = build_wide(binary);
  throw_if_cancelled(options.cancel);
  leaves_ = leaf_data(mesh, wide_, binary.primitive_indices, options.build_threads);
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

bool MeshBvh::is_leaf(std::uint32_t ref) const {
  if (!wide_is_leaf(ref)) return false;
  const std::size_t first = wide_leaf_first(ref), end = first + wide_leaf_count(ref);
  if (end > slots_) return false;
  auto starts = [&](std::size_t k) { return (leaf_starts_[k / 64] >> (k % 64) & 1) != 0; };
  // The leaves tile the slots in order: a leaf starts at `first` and the next one at `end`.
  if (!starts(first) || (end < slots_ && !starts(end))) return false;
  for (std::size_t k = first + 1; k < end; ++k)
    if (starts(k)) return false;
  return true;
}

std::optional<MeshHit> MeshBvh::closest_hit(const Ray& ray) const {
  std::uint32_t hint = 0;
  return closest_hit(ray, hint);
}

std::optional<MeshHit> MeshBvh::closest_hit(const Ray& ray, std::uint32_t& hint) const {
  LeafTester leaf(leaves_.data(), ray);
  float bound = ray.t_max;
  std::uint32_t skip = 0;
  // A hint is a leaf reference from an earlier call (anything else is ignored).
  const std::uint32_t h = hint;
  if (is_leaf(h)) {
    bound = leaf(h, bound);
    skip = h;
  }
  detail::traverse_wide_closest(wide_, ray, bound, skip, leaf,
                                [&](std::uint32_t ref) { prefetch_leaf(leaves_.data(), ref); });
  hint = leaf.best.found ? leaf.best.leaf : 0;
  if (!leaf.best.found) return std::nullopt;
  return leaf.best.hit;
}

void MeshBvh::closest_hits(std::span<const Ray> rays, std::span<std::optional<MeshHit>> out) const {
  // LeafTester has no default constructor: the slots' testers live in raw storage.
  alignas(LeafTester) unsigned char storage[detail::kStreamWidth * sizeof(LeafTester)];
  auto* testers = reinterpret_cast<LeafTester*>(storage);
  detail::traverse_wide_closest_stream(
      wide_, rays.size(),
      [&](int slot, std::size_t i) -> const Ray& {
        new (&testers[slot]) LeafTester(leaves_.data(), rays[i]);
        return rays[i];
      },
      [&](int slot, std::uint32_t ref, float bound) { return testers[slot](ref, bound); },
      [&](std::uint32_t ref) { prefetch_leaf(leaves_.data(), ref); },
      [&](int slot, std::size_t i) {
        const Closest& b = testers[slot].best;
        out[i] = b.found ? std::optional<MeshHit>(b.hit) : std::nullopt;
      });
}

void MeshBvh::closest_hits_coherent(std::span<const Ray> rays,
                                    std::span<std::optional<MeshHit>> out) const {
  constexpr int kP = detail::kPacketSize;
  // LeafTester has no default constructor: the lanes' testers live in raw storage.
  alignas(LeafTester) unsigned char storage[detail::kPacketLanes * kP * sizeof(LeafTester)];
  auto* testers = reinterpret_cast<LeafTester*>(storage);
  // Rays with no packet neighbour (a coarse grid, random rays): one at a time while the tree
  // stays in cache, else collected and cast together through the stream, which overlaps their
  // cache misses.
  const bool stream_lone = query_bytes() >= kStreamWorthBytes;
  std::vector<std::size_t> lone;
  std::vector<Ray> lone_rays;
  detail::traverse_wide_packets(
      wide_, rays,
      [&](int lane, std::size_t first, int count) {
        for (int j = 0; j < count; ++j)
          new (&testers[lane * kP + j]) LeafTester(leaves_.data(), rays[first + j]);
      },
      [&](int lane, int j, std::uint32_t ref, float bound) {
        return testers[lane * kP + j](ref, bound);
      },
      [&](std::uint32_t ref) { prefetch_leaf(leaves_.data(), ref); },
      [&](int lane, std::size_t first, int count) {
        for (int j = 0; j < count; ++j) {
          const Closest& b = testers[lane * kP + j].best;
          out[first + j] = b.found ? std::optional<MeshHit>(b.hit) : std::nullopt;
        }
      },
      [&](std::size_t i) {
        if (!stream_lone) {
          out[i] = closest_hit(rays[i]);
          return;
        }
        lone.push_back(i);
        lone_rays.push_back(rays[i]);
      });
  if (lone.empty()) return;
  std::vector<std::optional<MeshHit>> lone_hits(lone.size());
  closest_hits(lone_rays, lone_hits);
  for (std::size_t k = 0; k < lone.size(); ++k)
    out[lone[k]] = lone_hits[k];
}

bool MeshBvh::any_hit(const Ray& ray) const {
  const detail::LeafRay lr{WatertightRay(ray)};
  return detail::traverse_wide_any(wide_, ray, [&](std::uint32_t ref) {
    const std::uint32_t first = wide_leaf_first(ref);
    const std::uint32_t count = wide_leaf_count(ref);
    const float* base = leaves_.data() + std::size_t(detail::kLeafWords) * first;
    for (std::uint32_t g = 0; g < count; g += detail::kLeafLanes) {
      const int lanes = static_cast<int>(std::min<std::uint32_t>(count - g, detail::kLeafLanes));
      detail::LeafHits h;
      if (detail::intersect_leaf(lr, base, count, g, lanes, ray.t_min, ray.t_max, h)) return true;
    }
    return false;
  });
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
