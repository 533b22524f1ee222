// SPDX-License-Identifier: BSD-3-Clause
// MeshBvh's ray queries: the SIMD kernel translation unit, the only one of libsketch compiled
// with SKETCH_SIMD's -march (libsketch/CMakeLists.txt). Reached only through a constructed
// MeshBvh, whose constructor has checked that the CPU runs them (simd_support.h).
#include <algorithm>
#include <memory>
#include <new>
#include <vector>

#include "leaf_intersect.h"
#include "packet_traversal.h"
#include "sketch/bvh/mesh_bvh.h"
#include "wide_traversal.h"

namespace sketch {
namespace {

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

}  // namespace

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
  // Room for every ray up front, filled by index: growing a std::vector here would instantiate
  // vector code that baseline objects define too, and the linker might keep this file's -march
  // copy for them (tests/unit/simd_baseline_objects.sh refuses such shared symbols).
  std::unique_ptr<std::size_t[]> lone;
  std::unique_ptr<Ray[]> lone_rays;
  std::size_t lone_count = 0;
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
        if (!lone) {  // the first lone ray: most strokes have none, and pay nothing
          lone.reset(new std::size_t[rays.size()]);
          lone_rays.reset(new Ray[rays.size()]);
        }
        lone[lone_count] = i;
        lone_rays[lone_count] = rays[i];
        ++lone_count;
      });
  if (lone_count == 0) return;
  std::vector<std::optional<MeshHit>> lone_hits(lone_count);
  closest_hits(std::span<const Ray>(lone_rays.get(), lone_count), lone_hits);
  for (std::size_t k = 0; k < lone_count; ++k)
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

}  // namespace sketch
