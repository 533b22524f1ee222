#include "ray_sets.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>
#include <stdexcept>

#include "sketch/camera/camera.h"

namespace sketch::validation {
namespace {

struct Sphere {
  Vec3d center;
  double radius;
};

Sphere bounding_sphere(const TriangleMesh& mesh) {
  const BBox b = mesh.bounds();
  if (b.empty()) throw std::invalid_argument("validation: mesh has no finite vertex");
  const Vec3d lo(b.lower), hi(b.upper);
  const double r = 0.5 * length(hi - lo);
  return {(lo + hi) * 0.5, r > 0 ? r : 1.0};
}

class Sampler {
 public:
  explicit Sampler(std::uint64_t seed) : rng_(seed) {}
  double uniform(double lo = 0.0, double hi = 1.0) {
    return std::uniform_real_distribution<double>(lo, hi)(rng_);
  }
  std::size_t index(std::size_t n) {
    return std::uniform_int_distribution<std::size_t>(0, n - 1)(rng_);
  }
  bool coin() { return uniform() < 0.5; }
  Vec3d unit_vector() {
    const double z = uniform(-1, 1);
    const double phi = uniform(0, 2 * std::numbers::pi);
    const double s = std::sqrt(std::max(0.0, 1 - z * z));
    return {s * std::cos(phi), s * std::sin(phi), z};
  }
  /// Uniform direction within `half_angle` radians of unit vector n.
  Vec3d in_cone(const Vec3d& n, double half_angle) {
    const Vec3d helper = std::abs(n.x) < 0.6 ? Vec3d{1, 0, 0} : Vec3d{0, 1, 0};
    const Vec3d e1 = normalize(cross(n, helper));
    const Vec3d e2 = cross(n, e1);
    const double cos_max = std::cos(half_angle);
    const double z = uniform(cos_max, 1.0);
    const double phi = uniform(0, 2 * std::numbers::pi);
    const double s = std::sqrt(std::max(0.0, 1 - z * z));
    return n * z + e1 * (s * std::cos(phi)) + e2 * (s * std::sin(phi));
  }

 private:
  std::mt19937_64 rng_;
};

Vec3d triangle_normal(const TriangleMesh& mesh, std::uint32_t k) {
  const auto& t = mesh.triangles[k];
  const Vec3d a(mesh.positions[t[0]]), b(mesh.positions[t[1]]), c(mesh.positions[t[2]]);
  const Vec3d n = cross(b - a, c - a);
  const double len = length(n);
  return len > 0 ? n / len : Vec3d{0, 0, 1};
}

/// True when o + 1 * d is exactly `target`: each float subtraction target - o was exact (the
/// difference of two floats is exact in double for the magnitudes used here).
bool exact_through(const Vec3f& target, const Vec3f& o, const Vec3f& d) {
  for (int i = 0; i < 3; ++i)
    if (double(target[i]) - double(o[i]) != double(d[i])) return false;
  return true;
}

/// The ray from `origin` to the float point `target`, nudging the origin when that makes the
/// ray meet the target exactly. Returns whether it does.
bool aim(const Vec3d& origin, const Vec3f& target, Ray& ray) {
  const Vec3f o(origin);
  const Vec3f d = target - o;
  ray = Ray{o, d};
  if (exact_through(target, o, d)) return true;
  const Vec3f o2 = target - d;
  const Vec3f d2 = target - o2;
  if (!exact_through(target, o2, d2) || d2 == Vec3f{}) return false;
  ray = Ray{o2, d2};
  return true;
}

/// Origin for a ray aimed at `target`: on the bounding sphere, or off the surface in a cone
/// around the local normal (either side) at a random distance.
Vec3d aimed_origin(Sampler& s, const Sphere& sphere, const Vec3f& target, const Vec3d& normal) {
  if (s.coin()) return sphere.center + s.unit_vector() * (1.5 * sphere.radius);
  const Vec3d n = s.coin() ? normal : -normal;
  const double dist = sphere.radius * std::exp(s.uniform(std::log(0.01), std::log(1.0)));
  return Vec3d(target) + s.in_cone(n, 75.0 * std::numbers::pi / 180.0) * dist;
}

}  // namespace

const char* to_string(RayKind kind) {
  switch (kind) {
    case RayKind::random:
      return "random";
    case RayKind::stroke:
      return "stroke";
    case RayKind::edge:
      return "edge";
    case RayKind::vertex:
      return "vertex";
  }
  return "?";
}

std::vector<SharedEdge> shared_edges(const TriangleMesh& mesh) {
  struct HalfEdge {
    std::uint32_t a, b, tri;
  };
  std::vector<HalfEdge> all;
  all.reserve(mesh.triangle_count() * 3);
  for (std::uint32_t k = 0; k < mesh.triangle_count(); ++k) {
    if (!triangle_usable(mesh, k)) continue;
    const auto& t = mesh.triangles[k];
    for (int e = 0; e < 3; ++e) {
      const std::uint32_t a = t[e], b = t[(e + 1) % 3];
      all.push_back({std::min(a, b), std::max(a, b), k});
    }
  }
  std::sort(all.begin(), all.end(), [](const HalfEdge& x, const HalfEdge& y) {
    return x.a != y.a ? x.a < y.a : (x.b != y.b ? x.b < y.b : x.tri < y.tri);
  });
  std::vector<SharedEdge> edges;
  for (std::size_t i = 0; i + 1 < all.size();) {
    std::size_t j = i + 1;
    while (j < all.size() && all[j].a == all[i].a && all[j].b == all[i].b)
      ++j;
    if (j - i >= 2)
      edges.push_back(
          {all[i].a, all[i].b, {all[i].tri, all[i + 1].tri}, static_cast<std::uint32_t>(j - i)});
    i = j;
  }
  return edges;
}

RaySet random_rays(const TriangleMesh& mesh, std::size_t count, std::uint64_t seed) {
  Sampler s(seed);
  const Sphere sphere = bounding_sphere(mesh);
  const BBox b = mesh.bounds();
  const Vec3d lo(b.lower), hi(b.upper);
  const Vec3d grow = (hi - lo) * 0.05;
  RaySet set;
  set.kind = RayKind::random;
  set.rays.reserve(count);
  while (set.rays.size() < count) {
    const Vec3d o = sphere.center + s.unit_vector() * (2.0 * sphere.radius);
    const Vec3d p{s.uniform(lo.x - grow.x, hi.x + grow.x), s.uniform(lo.y - grow.y, hi.y + grow.y),
                  s.uniform(lo.z - grow.z, hi.z + grow.z)};
    const Vec3f of(o);
    const Vec3f d = Vec3f(p) - of;
    if (d == Vec3f{}) continue;
    set.rays.push_back(Ray{of, d});
  }
  return set;
}

RaySet stroke_rays(const TriangleMesh& mesh, std::size_t count, std::uint64_t seed) {
  Sampler s(seed);
  const Sphere sphere = bounding_sphere(mesh);
  RaySet set;
  set.kind = RayKind::stroke;
  set.rays.reserve(count);
  constexpr std::size_t kSamplesPerStroke = 400;
  while (set.rays.size() < count) {
    Camera cam;
    cam.viewport_width = 1200;
    cam.viewport_height = 900;
    cam.view_angle = 30;
    cam.focal_point = sphere.center + s.unit_vector() * (0.2 * sphere.radius);
    const Vec3d dir = s.unit_vector();
    cam.position = cam.focal_point + dir * (s.uniform(2.0, 4.0) * sphere.radius);
    Vec3d up = s.unit_vector();
    if (length(cross(up, dir)) < 0.1) up = std::abs(dir.x) < 0.6 ? Vec3d{1, 0, 0} : Vec3d{0, 1, 0};
    cam.view_up = up;
    // A smooth curve: a sum of two sinusoids per axis, kept inside the viewport.
    const double ax = s.uniform(0.1, 0.45), ay = s.uniform(0.1, 0.45);
    const double fx = s.uniform(0.3, 2.0), fy = s.uniform(0.3, 2.0);
    const double px = s.uniform(0, 6.3), py = s.uniform(0, 6.3);
    const double wobble = s.uniform(0.0, 0.04);
    for (std::size_t i = 0; i < kSamplesPerStroke && set.rays.size() < count; ++i) {
      const double u = double(i) / (kSamplesPerStroke - 1);
      const double x =
          0.5 + ax * std::sin(2 * std::numbers::pi * fx * u + px) + wobble * std::sin(37 * u + px);
      const double y =
          0.5 + ay * std::sin(2 * std::numbers::pi * fy * u + py) + wobble * std::cos(29 * u + py);
      set.rays.push_back(cam.ray(x * cam.viewport_width, y * cam.viewport_height).to_float());
    }
  }
  return set;
}

RaySet edge_rays(const TriangleMesh& mesh, const std::vector<SharedEdge>& edges, std::size_t count,
                 std::uint64_t seed) {
  Sampler s(seed);
  const Sphere sphere = bounding_sphere(mesh);
  RaySet set;
  set.kind = RayKind::edge;
  if (edges.empty()) return set;
  set.rays.reserve(count);
  while (set.rays.size() < count) {
    const SharedEdge& e = edges[s.index(edges.size())];
    const Vec3f a = mesh.positions[e.a], b = mesh.positions[e.b];
    const float t = s.coin() ? 0.5f : static_cast<float>(s.uniform(0.05, 0.95));
    const Vec3f target = a + (b - a) * t;
    const Vec3d n = normalize(triangle_normal(mesh, e.t[0]) + triangle_normal(mesh, e.t[1]) +
                              Vec3d{1e-9, 2e-9, 3e-9});
    Ray ray;
    const bool exact = aim(aimed_origin(s, sphere, target, n), target, ray);
    if (ray.direction == Vec3f{}) continue;
    set.exact_through += exact ? 1 : 0;
    set.rays.push_back(ray);
    set.neighbours.push_back(e.t);
    set.edge_vertices.push_back({e.a, e.b});
    set.edge_uses.push_back(e.uses);
  }
  return set;
}

RaySet vertex_rays(const TriangleMesh& mesh, std::size_t count, std::uint64_t seed) {
  Sampler s(seed);
  const Sphere sphere = bounding_sphere(mesh);
  std::vector<Vec3d> normal(mesh.positions.size());
  std::vector<int> uses(mesh.positions.size(), 0);
  for (std::uint32_t k = 0; k < mesh.triangle_count(); ++k) {
    if (!triangle_usable(mesh, k)) continue;
    for (std::uint32_t v : mesh.triangles[k]) {
      normal[v] += triangle_normal(mesh, k);
      ++uses[v];
    }
  }
  std::vector<std::uint32_t> shared;
  for (std::uint32_t v = 0; v < mesh.positions.size(); ++v)
    if (uses[v] >= 2) shared.push_back(v);
  RaySet set;
  set.kind = RayKind::vertex;
  if (shared.empty()) return set;
  set.rays.reserve(count);
  while (set.rays.size() < count) {
    const std::uint32_t v = shared[s.index(shared.size())];
    const Vec3f target = mesh.positions[v];
    const Vec3d n = normalize(normal[v] + Vec3d{1e-9, 2e-9, 3e-9});
    Ray ray;
    const bool exact = aim(aimed_origin(s, sphere, target, n), target, ray);
    if (ray.direction == Vec3f{}) continue;
    set.exact_through += exact ? 1 : 0;
    set.rays.push_back(ray);
    set.target_vertex.push_back(v);
  }
  return set;
}

std::string hex(const Ray& ray) {
  char buf[256];
  std::snprintf(buf, sizeof buf, "Ray{{%af, %af, %af}, {%af, %af, %af}}", ray.origin.x,
                ray.origin.y, ray.origin.z, ray.direction.x, ray.direction.y, ray.direction.z);
  return buf;
}

}  // namespace sketch::validation
