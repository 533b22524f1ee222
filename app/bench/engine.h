// SPDX-License-Identifier: GPL-3.0-or-later
// A ray-casting engine as the benchmark sees it: build an acceleration structure over a mesh,
// then answer closest-hit queries. One adapter per library (sketch, Embree, CGAL, VTK), each in
// its own .cpp so that only that file includes the library.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "sketch/geometry/ray.h"
#include "sketch/mesh/mesh.h"

namespace sketch::bench {

/// Closest hit of one ray: `hit` false for a miss (then t and triangle are meaningless).
struct CastResult {
  float t = -1;
  std::uint32_t triangle = 0;
  bool hit = false;
};

class Engine {
 public:
  virtual ~Engine() = default;
  /// Builds the acceleration structure over `mesh` (which outlives it) with up to `threads`
  /// threads where the library can build in parallel.
  virtual void build(const TriangleMesh& mesh, int threads) = 0;
  /// Closest hit of each ray, in order. Must be callable from several threads at once on
  /// disjoint ranges when thread_safe() is true; rays are given in the order they were made, so
  /// an engine may exploit the coherence of consecutive rays (a stroke).
  virtual void cast(std::span<const Ray> rays, std::span<CastResult> out) const = 0;
  virtual bool thread_safe() const { return true; }
  /// Bytes of the acceleration structure (the mesh's own arrays are not counted when shared).
  virtual std::size_t bytes() const = 0;
  /// Frees the structure, so only one engine's structure is alive at a time.
  virtual void release() = 0;
};

/// The engine called `name` (as given to --engines), or nullptr when it was not compiled in.
std::unique_ptr<Engine> make_engine(const std::string& name);
/// Names make_engine understands in this build, in the order the bench lists them.
std::vector<std::string> available_engines();
/// Every name the bench knows, available or not.
std::vector<std::string> known_engines();

}  // namespace sketch::bench
