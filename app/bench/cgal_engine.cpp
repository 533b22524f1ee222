// SPDX-License-Identifier: GPL-3.0-or-later
// CGAL adapter: AABB_tree over Triangle_3 primitives (Simple_cartesian<double>), closest hit by
// AABB_tree::first_intersection. The only file of the bench that includes CGAL.
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Simple_cartesian.h>

#include <optional>
#include <vector>

#include "bench/engine_factories.h"

namespace sketch::bench {
namespace {

using Kernel = CGAL::Simple_cartesian<double>;
using Point = Kernel::Point_3;
using Triangle = Kernel::Triangle_3;
using Iterator = std::vector<Triangle>::const_iterator;
using Primitive = CGAL::AABB_triangle_primitive<Kernel, Iterator>;
using Traits = CGAL::AABB_traits<Kernel, Primitive>;
using Tree = CGAL::AABB_tree<Traits>;

class CgalEngine final : public Engine {
 public:
  void build(const TriangleMesh& mesh, int) override {
    release();
    auto p = [&](std::uint32_t i) {
      const Vec3f& v = mesh.positions[i];
      return Point(v.x, v.y, v.z);
    };
    triangles_.reserve(mesh.triangle_count());
    ids_.reserve(mesh.triangle_count());
    for (std::uint32_t k = 0; k < mesh.triangle_count(); ++k) {
      if (!triangle_usable(mesh, k)) continue;
      const auto& t = mesh.triangles[k];
      triangles_.emplace_back(p(t[0]), p(t[1]), p(t[2]));
      ids_.push_back(k);
    }
    tree_.emplace(triangles_.cbegin(), triangles_.cend());
    tree_->build();
  }

  void cast(std::span<const Ray> rays, std::span<CastResult> out) const override {
    for (std::size_t i = 0; i < rays.size(); ++i) {
      const Ray& r = rays[i];
      const Point o(r.origin.x, r.origin.y, r.origin.z);
      const Kernel::Vector_3 d(r.direction.x, r.direction.y, r.direction.z);
      const auto hit = tree_->first_intersection(Kernel::Ray_3(o, d));
      CastResult& res = out[i];
      res.hit = false;
      if (!hit) continue;
      const Point* q = boost::get<Point>(&hit->first);
      if (!q) {  // a segment: the ray runs in the triangle's plane; take its near end
        const auto* s = boost::get<Kernel::Segment_3>(&hit->first);
        if (!s) continue;
        q = CGAL::squared_distance(o, s->source()) < CGAL::squared_distance(o, s->target())
                ? &s->source()
                : &s->target();
      }
      const double dd = d.squared_length();
      res.hit = true;
      res.t = static_cast<float>(((*q - o) * d) / dd);
      res.triangle = ids_[static_cast<std::size_t>(hit->second - triangles_.cbegin())];
    }
  }

  std::size_t bytes() const override {
    // AABB_tree keeps its primitives and n-1 nodes (a box and two pointers); the triangle
    // copies it points into are counted too, since the tree cannot work without them.
    const std::size_t n = triangles_.size();
    const std::size_t node = sizeof(CGAL::Bbox_3) + 2 * sizeof(void*);
    return n * (sizeof(Triangle) + sizeof(Primitive) + sizeof(std::uint32_t)) +
           (n > 0 ? n - 1 : 0) * node;
  }

  void release() override {
    tree_.reset();
    triangles_ = {};
    ids_ = {};
  }

 private:
  std::vector<Triangle> triangles_;
  std::vector<std::uint32_t> ids_;
  std::optional<Tree> tree_;
};

}  // namespace

std::unique_ptr<Engine> make_cgal_engine() {
  return std::make_unique<CgalEngine>();
}

}  // namespace sketch::bench
