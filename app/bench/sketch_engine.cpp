// SPDX-License-Identifier: GPL-3.0-or-later
// libsketch adapter: MeshBvh (8-wide BVH collapsed from the binned SAH tree). Three ways to cast,
// all with the same answers: "sketch" as a StrokeCaster casts a whole stroke (packets of
// consecutive rays that share their origin, MeshBvh::closest_hits_coherent), "sketch-plain"
// MeshBvh::closest_hit per ray, "sketch-stream" MeshBvh::closest_hits (eight rays traced at once,
// their steps interleaved).
#include <algorithm>
#include <optional>

#include "bench/engine_factories.h"
#include "sketch/bvh/mesh_bvh.h"
#include "sketch/bvh/stroke_caster.h"

namespace sketch::bench {
namespace {

class SketchEngine final : public Engine {
 public:
  explicit SketchEngine(SketchMode mode) : mode_(mode) {}

  void build(const TriangleMesh& mesh, int threads) override {
    release();
    MeshBvh::Options options;
    options.build_threads = threads;
    bvh_.emplace(mesh, options);
  }

  void cast(std::span<const Ray> rays, std::span<CastResult> out) const override {
    auto put = [](const std::optional<MeshHit>& h, CastResult& r) {
      r.hit = h.has_value();
      r.t = h ? h->t : -1.0f;
      r.triangle = h ? h->triangle : 0;
    };
    if (mode_ == SketchMode::plain) {
      for (std::size_t i = 0; i < rays.size(); ++i)
        put(bvh_->closest_hit(rays[i]), out[i]);
      return;
    }
    // The batch calls, in blocks so the hits buffer stays small.
    std::optional<MeshHit> hits[1024];
    for (std::size_t b = 0; b < rays.size(); b += 1024) {
      const std::size_t n = std::min<std::size_t>(1024, rays.size() - b);
      if (mode_ == SketchMode::stroke)
        StrokeCaster(*bvh_).cast(rays.subspan(b, n), std::span(hits, n));
      else
        bvh_->closest_hits(rays.subspan(b, n), std::span(hits, n));
      for (std::size_t i = 0; i < n; ++i)
        put(hits[i], out[b + i]);
    }
  }

  std::size_t bytes() const override { return bvh_ ? bvh_->memory_bytes() : 0; }
  void release() override { bvh_.reset(); }

 private:
  SketchMode mode_;
  std::optional<MeshBvh> bvh_;
};

}  // namespace

std::unique_ptr<Engine> make_sketch_engine(SketchMode mode) {
  return std::make_unique<SketchEngine>(mode);
}

}  // namespace sketch::bench
