// SPDX-License-Identifier: BSD-3-Clause
// Regions already cut: measuring a document again (the app refreshes its table on every
// change) cuts only the closed curves that changed.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <unordered_map>

#include "sketch/annotations/region.h"

namespace sketch {

/// The area of each region asked for, keyed by everything it depends on: the mesh (its
/// identity and placement in the world), the path's bound points and the side. A curve that
/// does not bound a region is remembered too (the same RegionError again). Not thread-safe.
class RegionCache {
 public:
  /// The area of the region `path` bounds on `scene`, cut on the first request (area only).
  /// Throws RegionError as cut_region does.
  double area(const Scene& scene, const SurfacePath& path, const RegionSide& side);

  std::size_t size() const { return entries_.size(); }
  void clear() { entries_.clear(); }

  /// At most this many regions are kept; the cache starts afresh beyond it.
  static constexpr std::size_t kMaxEntries = 100000;

 private:
  struct Entry {
    double area = 0;
    std::string error;  ///< non-empty: the RegionError's message
  };
  std::unordered_map<std::uint64_t, Entry> entries_;
};

}  // namespace sketch
