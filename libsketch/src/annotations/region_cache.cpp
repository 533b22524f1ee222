// SPDX-License-Identifier: BSD-3-Clause
// The region cache: a 64-bit FNV-1a key over what a region's area depends on.
#include "sketch/annotations/region_cache.h"

#include <cstring>

namespace sketch {
namespace {

class Key {
 public:
  template <typename T>
  void add(const T& value) {
    unsigned char bytes[sizeof(T)];
    std::memcpy(bytes, &value, sizeof(T));
    for (unsigned char b : bytes) {
      hash_ ^= b;
      hash_ *= 0x100000001b3ull;
    }
  }
  void add_point(const SurfaceHit& h) {
    add(h.surface);
    add(h.triangle);
    add(h.b1);
    add(h.b2);
  }
  std::uint64_t value() const { return hash_; }

 private:
  std::uint64_t hash_ = 0xcbf29ce484222325ull;
};

std::uint64_t key_of(const Scene& scene, const SurfacePath& path, const RegionSide& side) {
  Key k;
  const int surface = path.points.empty() ? -1 : path.points[0].surface;
  k.add(surface);
  if (surface >= 0 && surface < scene.surface_count() && scene.kind(surface) == SurfaceKind::mesh) {
    // The mesh itself (its address): another mesh, another region.
    k.add(reinterpret_cast<std::uintptr_t>(&scene.mesh(surface)));
    for (double v : scene.placement(surface).m)
      k.add(v);
  }
  k.add(path.closed);
  k.add(path.points.size());
  for (const SurfaceHit& h : path.points)
    k.add_point(h);
  k.add(side.seed.has_value());
  if (side.seed) k.add_point(*side.seed);
  return k.value();
}

}  // namespace

double RegionCache::area(const Scene& scene, const SurfacePath& path, const RegionSide& side) {
  const std::uint64_t key = key_of(scene, path, side);
  auto found = entries_.find(key);
  if (found == entries_.end()) {
    if (entries_.size() >= kMaxEntries) entries_.clear();
    Entry e;
    try {
      e.area = cut_region(scene, path, side, RegionDetail::area_only).area;
    } catch (const RegionError& error) {
      e.error = error.what();
    }
    found = entries_.emplace(key, std::move(e)).first;
  }
  if (!found->second.error.empty()) throw RegionError(found->second.error);
  return found->second.area;
}

}  // namespace sketch
