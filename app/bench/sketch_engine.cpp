// libsketch adapter: MeshBvh (8-wide BVH collapsed from the binned SAH tree). The default engine
// casts the rays in order through a StrokeCaster, which traces runs of rays from one origin as
// packets; the "plain" engine calls MeshBvh::closest_hit per ray. Both give the same answers.
#include <algorithm>
#include <cstdlib>
#include <optional>
#include <string>

#include "bench/engine_factories.h"
#include "sketch/mesh_bvh.h"
#include "sketch/stroke_caster.h"

namespace sketch::bench {
namespace {

class SketchEngine final : public Engine {
 public:
  explicit SketchEngine(bool plain) : plain_(plain) {}

  void build(const TriangleMesh& mesh, int threads) override {
    release();
    MeshBvh::Options options;
    options.build_threads = threads;
    if (const char* v = std::getenv("SKETCH_TC")) options.sah.traversal_cost = std::stof(v);
    if (const char* v = std::getenv("SKETCH_IC")) options.sah.intersection_cost = std::stof(v);
    if (const char* v = std::getenv("SKETCH_LEAF")) options.sah.max_leaf_size = std::stoi(v);
    bvh_.emplace(mesh, options);
  }

  void cast(std::span<const Ray> rays, std::span<CastResult> out) const override {
    auto put = [](const std::optional<MeshHit>& h, CastResult& r) {
      r.hit = h.has_value();
      r.t = h ? h->t : -1.0f;
      r.triangle = h ? h->triangle : 0;
    };
    if (plain_) {
      for (std::size_t i = 0; i < rays.size(); ++i) put(bvh_->closest_hit(rays[i]), out[i]);
      return;
    }
    // In blocks, so the hits buffer stays small.
    const StrokeCaster caster(*bvh_);
    std::optional<MeshHit> hits[1024];
    for (std::size_t b = 0; b < rays.size(); b += 1024) {
      const std::size_t n = std::min<std::size_t>(1024, rays.size() - b);
      caster.cast(rays.subspan(b, n), std::span(hits, n));
      for (std::size_t i = 0; i < n; ++i) put(hits[i], out[b + i]);
    }
  }

  std::size_t bytes() const override { return bvh_ ? bvh_->memory_bytes() : 0; }
  void release() override { bvh_.reset(); }

 private:
  bool plain_;
  std::optional<MeshBvh> bvh_;
};

}  // namespace

std::unique_ptr<Engine> make_sketch_engine(bool plain) {
  return std::make_unique<SketchEngine>(plain);
}

}  // namespace sketch::bench
