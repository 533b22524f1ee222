// SPDX-License-Identifier: GPL-3.0-or-later
// The only CGAL translation unit of the validation tests.
#include "exact_reference.h"

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <iterator>
#include <vector>

namespace sketch::validation {
namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = K::Point_3;
using Vector = K::Vector_3;
using Ray3 = K::Ray_3;
using Segment3 = K::Segment_3;
using Triangle3 = K::Triangle_3;
using Triangles = std::vector<Triangle3>;
using Primitive = CGAL::AABB_triangle_primitive<K, Triangles::const_iterator>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive>>;

Point to_point(const Vec3f& p) {
  return {double(p.x), double(p.y), double(p.z)};
}
Vector to_vector(const Vec3f& v) {
  return {double(v.x), double(v.y), double(v.z)};
}
Ray3 to_cgal(const Ray& r) {
  return {to_point(r.origin), to_vector(r.direction)};
}

constexpr int kOffsets = 16;

/// Unit offsets perpendicular to d, evenly spread over the circle at an odd phase.
std::array<Vec3d, kOffsets> perpendicular_offsets(const Vec3d& d) {
  const Vec3d n = normalize(d);
  const Vec3d helper = std::abs(n.x) < 0.6 ? Vec3d{1, 0, 0} : Vec3d{0, 1, 0};
  const Vec3d e1 = normalize(cross(n, helper));
  const Vec3d e2 = cross(n, e1);
  std::array<Vec3d, kOffsets> out;
  for (int i = 0; i < kOffsets; ++i) {
    const double a = 0.3183 + 2 * 3.141592653589793 * i / kOffsets;
    out[i] = e1 * std::cos(a) + e2 * std::sin(a);
  }
  return out;
}

Ray3 translated(const Ray& r, const Vec3d& offset) {
  const Vec3d o = Vec3d(r.origin) + offset;
  return {Point(o.x, o.y, o.z), to_vector(r.direction)};
}

}  // namespace

struct ExactReference::Impl {
  Triangles triangles;             // usable triangles only
  std::vector<std::uint32_t> ids;  // their ids in the mesh
  std::vector<std::int64_t> slot;  // mesh id -> index in `triangles`, -1 if unusable
  Tree tree;

  std::uint32_t id_of(Triangles::const_iterator it) const {
    return ids[static_cast<std::size_t>(it - triangles.begin())];
  }
};

ExactReference::ExactReference(const TriangleMesh& mesh) : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.slot.assign(mesh.triangle_count(), -1);
  for (std::uint32_t k = 0; k < mesh.triangle_count(); ++k) {
    if (!triangle_usable(mesh, k)) continue;
    const auto& t = mesh.triangles[k];
    m.slot[k] = static_cast<std::int64_t>(m.triangles.size());
    m.triangles.emplace_back(to_point(mesh.positions[t[0]]), to_point(mesh.positions[t[1]]),
                             to_point(mesh.positions[t[2]]));
    m.ids.push_back(k);
  }
  m.tree.insert(m.triangles.cbegin(), m.triangles.cend());
  m.tree.build();
}

ExactReference::~ExactReference() = default;

std::size_t ExactReference::usable_triangles() const {
  return impl_->triangles.size();
}

std::optional<ReferenceHit> ExactReference::first_intersection(const Ray& ray) const {
  const Ray3 r = to_cgal(ray);
  const auto hit = impl_->tree.first_intersection(r);
  if (!hit) return std::nullopt;
  // A ray in the plane of a triangle meets it in a segment: take the end nearer the origin.
  Point p;
  if (const Point* q = boost::get<Point>(&hit->first)) {
    p = *q;
  } else {
    const Segment3& s = boost::get<Segment3>(hit->first);
    p = CGAL::compare_distance_to_point(r.source(), s.source(), s.target()) == CGAL::SMALLER
            ? s.source()
            : s.target();
  }
  const Vector d = r.to_vector();
  const double t = ((p - r.source()) * d) / d.squared_length();
  return ReferenceHit{t, impl_->id_of(hit->second)};
}

bool ExactReference::hits_any(const Ray& ray) const {
  return impl_->tree.do_intersect(to_cgal(ray));
}

bool ExactReference::hits_triangle(const Ray& ray, std::uint32_t k) const {
  const std::int64_t s = impl_->slot.at(k);
  if (s < 0) return false;
  return CGAL::do_intersect(to_cgal(ray), impl_->triangles[static_cast<std::size_t>(s)]);
}

Robustness ExactReference::hits_any_robustness(const Ray& ray, double delta) const {
  const bool answer = hits_any(ray);
  for (const Vec3d& u : perpendicular_offsets(Vec3d(ray.direction)))
    if (impl_->tree.do_intersect(translated(ray, u * delta)) != answer) return Robustness::grazing;
  if (answer) {
    // A ray at a shallow angle to the surface moves its hit point much further along its own
    // direction than across it; offsets in the plane of the nearest contact move it evenly.
    const auto t = touches(ray);
    const Triangle3& tri =
        impl_->triangles[static_cast<std::size_t>(impl_->slot[t.front().triangle])];
    const Vector n = CGAL::normal(tri[0], tri[1], tri[2]);
    const Vec3d normal{n.x(), n.y(), n.z()};
    for (const Vec3d& u : perpendicular_offsets(normal))
      if (!impl_->tree.do_intersect(translated(ray, u * delta))) return Robustness::grazing;
  }
  return Robustness::robust;
}

bool ExactReference::hits_before_robustly(const Ray& ray, double t_end, double delta) const {
  const Vec3d o(ray.origin), d(ray.direction);
  const auto segment = [&](const Vec3d& offset) {
    const Vec3d a = o + offset, b = o + offset + d * t_end;
    return Segment3(Point(a.x, a.y, a.z), Point(b.x, b.y, b.z));
  };
  if (!impl_->tree.do_intersect(segment({}))) return false;
  for (const Vec3d& u : perpendicular_offsets(d))
    if (!impl_->tree.do_intersect(segment(u * delta))) return false;
  const auto t = touches(ray);
  if (t.empty()) return false;
  const Triangle3& tri =
      impl_->triangles[static_cast<std::size_t>(impl_->slot[t.front().triangle])];
  const Vector n = CGAL::normal(tri[0], tri[1], tri[2]);
  for (const Vec3d& u : perpendicular_offsets(Vec3d{n.x(), n.y(), n.z()}))
    if (!impl_->tree.do_intersect(segment(u * delta))) return false;
  return true;
}

std::vector<ExactReference::Touch> ExactReference::touches(const Ray& ray) const {
  const Ray3 r = to_cgal(ray);
  std::vector<Triangles::const_iterator> hit;
  impl_->tree.all_intersected_primitives(r, std::back_inserter(hit));
  const Vector d = r.to_vector();
  std::vector<Touch> out;
  for (auto it : hit) {
    const Triangle3& tri = *it;
    // The line's side of each edge: sign of det(d, a - o, b - o), exact.
    const auto side = [&](const Point& a, const Point& b) {
      return CGAL::orientation(d, a - r.source(), b - r.source());
    };
    const CGAL::Orientation s0 = side(tri[0], tri[1]), s1 = side(tri[1], tri[2]),
                            s2 = side(tri[2], tri[0]);
    const bool interior = s0 != CGAL::COPLANAR && s0 == s1 && s1 == s2;
    double t = 0;
    const auto x = CGAL::intersection(r, tri);
    if (x) {
      if (const Point* p = boost::get<Point>(&*x)) {
        t = ((*p - r.source()) * d) / d.squared_length();
      } else if (const Segment3* sg = boost::get<Segment3>(&*x)) {
        t = std::min((sg->source() - r.source()) * d, (sg->target() - r.source()) * d) /
            d.squared_length();
      }
    }
    out.push_back({impl_->id_of(it), t, interior});
  }
  std::sort(out.begin(), out.end(), [](const Touch& a, const Touch& b) { return a.t < b.t; });
  return out;
}

bool ExactReference::opposite_sides(const Ray& ray, const Vec3f& a, const Vec3f& b, const Vec3f& c0,
                                    const Vec3f& c1) {
  const Point o = to_point(ray.origin);
  const CGAL::Orientation s0 = CGAL::orientation(o, to_point(a), to_point(b), to_point(c0));
  const CGAL::Orientation s1 = CGAL::orientation(o, to_point(a), to_point(b), to_point(c1));
  return s0 != CGAL::COPLANAR && s1 != CGAL::COPLANAR && s0 != s1;
}

int ExactReference::orientation(const Vec3f& o, const Vec3f& a, const Vec3f& b, const Vec3f& c) {
  switch (CGAL::orientation(to_point(o), to_point(a), to_point(b), to_point(c))) {
    case CGAL::POSITIVE:
      return 1;
    case CGAL::NEGATIVE:
      return -1;
    default:
      return 0;
  }
}

}  // namespace sketch::validation
