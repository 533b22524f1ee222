#include "bench/ray_sets.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>
#include <unordered_map>

#include "sketch/bvh/mesh_bvh.h"

namespace sketch::bench {
namespace {

using Rng = std::mt19937_64;

double uniform(Rng& rng, double lo = 0, double hi = 1) {
  return lo + (hi - lo) * (double(rng() >> 11) * 0x1.0p-53);
}

Vec3d random_unit(Rng& rng) {
  const double z = uniform(rng, -1, 1);
  const double phi = uniform(rng, 0, 2 * std::numbers::pi);
  const double r = std::sqrt(std::max(0.0, 1 - z * z));
  return {r * std::cos(phi), r * std::sin(phi), z};
}

struct Frame {
  Vec3d center;
  double radius;
};

Frame frame_of(const TriangleMesh& mesh) {
  const BBox b = mesh.bounds();
  return {Vec3d(b.center()), 0.5 * length(Vec3d(b.diagonal()))};
}

/// A camera on a random side of the mesh whose view just contains its bounding sphere.
Camera random_camera(const Frame& f, Rng& rng) {
  Camera c;
  c.viewport_width = 1600;
  c.viewport_height = 1200;
  c.view_angle = 30;
  const Vec3d dir = random_unit(rng);
  const double dist = f.radius / std::sin(c.view_angle * std::numbers::pi / 360.0) * 1.05;
  c.position = f.center + dir * dist;
  c.focal_point = f.center;
  c.view_up = std::abs(dir.z) < 0.9 ? Vec3d{0, 0, 1} : Vec3d{0, 1, 0};
  return c;
}

Ray random_ray(const Frame& f, const BBox& box, Rng& rng) {
  const Vec3d o = f.center + random_unit(rng) * (2.0 * f.radius);
  const Vec3d target{uniform(rng, box.lower.x, box.upper.x), uniform(rng, box.lower.y, box.upper.y),
                     uniform(rng, box.lower.z, box.upper.z)};
  return RayD{o, normalize(target - o)}.to_float();
}

/// A pen stroke over the mesh: a random walk of 1.5 px steps whose heading turns smoothly, and
/// turns away when the next sample would leave the mesh or the viewport.
Stroke random_stroke(const TriangleMesh& mesh, const MeshBvh& bvh, const Frame& f, Rng& rng) {
  Stroke s;
  s.camera = random_camera(f, rng);
  const Camera& cam = s.camera;
  auto on_mesh = [&](double x, double y) {
    if (x < 0 || y < 0 || x > cam.viewport_width || y > cam.viewport_height) return false;
    return bvh.any_hit(cam.ray(x, y).to_float());
  };
  double x = cam.viewport_width / 2, y = cam.viewport_height / 2;
  for (int attempt = 0; attempt < 100; ++attempt) {
    const auto& t = mesh.triangles[rng() % mesh.triangle_count()];
    const Vec3d c =
        (Vec3d(mesh.positions[t[0]]) + Vec3d(mesh.positions[t[1]]) + Vec3d(mesh.positions[t[2]])) *
        (1.0 / 3.0);
    const Vec3d d = cam.to_display(c);
    if (on_mesh(d.x, d.y)) {
      x = d.x;
      y = d.y;
      break;
    }
  }
  double heading = uniform(rng, 0, 2 * std::numbers::pi);
  double turn = 0;
  constexpr double kStep = 1.5;
  s.points.reserve(kStrokeSamples);
  for (std::size_t i = 0; i < kStrokeSamples; ++i) {
    s.points.push_back({x, y});
    turn = std::clamp(turn + uniform(rng, -0.02, 0.02), -0.06, 0.06);
    heading += turn;
    double nx = x + kStep * std::cos(heading), ny = y + kStep * std::sin(heading);
    for (int k = 1; k <= 12 && !on_mesh(nx, ny); ++k) {
      const double h = heading + (k % 2 ? 1 : -1) * 0.4 * ((k + 1) / 2);
      nx = x + kStep * std::cos(h);
      ny = y + kStep * std::sin(h);
      if (on_mesh(nx, ny)) heading = h;
    }
    x = nx;
    y = ny;
  }
  return s;
}

void append_grid(const Frame& f, Rng& rng, std::size_t n, std::vector<Ray>& rays) {
  const Camera cam = random_camera(f, rng);
  const int side = 64;
  for (int j = 0; j < side && n > 0; ++j)
    for (int i = 0; i < side && n > 0; ++i, --n)
      rays.push_back(
          cam.ray((i + 0.5) * cam.viewport_width / side, (j + 0.5) * cam.viewport_height / side)
              .to_float());
}

/// Does the line o + t d (t > 0) meet triangle abc, edges included? In double, where the
/// float inputs are exact and the products nearly so: far finer than float rounding.
bool hits_exactly(const Vec3d& o, const Vec3d& d, const Vec3d& a, const Vec3d& b, const Vec3d& c) {
  const double u = dot(d, cross(b - o, c - o));
  const double v = dot(d, cross(c - o, a - o));
  const double w = dot(d, cross(a - o, b - o));
  const bool inside = (u >= 0 && v >= 0 && w >= 0) || (u <= 0 && v <= 0 && w <= 0);
  if (!inside || (u == 0 && v == 0 && w == 0)) return false;
  const Vec3d n = cross(b - a, c - a);
  return dot(n, a - o) / dot(n, d) > 0;
}

}  // namespace

RayKind parse_ray_kind(const std::string& name) {
  if (name == "stroke") return RayKind::stroke;
  if (name == "mixed") return RayKind::mixed;
  if (name == "random") return RayKind::random;
  throw std::invalid_argument("--kind must be stroke, mixed or random, not '" + name + "'");
}

const char* ray_kind_name(RayKind kind) {
  switch (kind) {
    case RayKind::stroke:
      return "stroke";
    case RayKind::mixed:
      return "mixed";
    case RayKind::random:
      return "random";
  }
  return "?";
}

RaySet make_ray_set(RayKind kind, const TriangleMesh& mesh, std::size_t count, std::uint64_t seed) {
  RaySet set;
  if (mesh.triangle_count() == 0 || count == 0) return set;
  Rng rng(seed);
  const Frame f = frame_of(mesh);
  const BBox box = mesh.bounds();
  if (kind == RayKind::random) {
    for (std::size_t i = 0; i < count; ++i)
      set.rays.push_back(random_ray(f, box, rng));
  } else if (kind == RayKind::mixed) {
    const std::size_t grids = count / 2;
    while (set.rays.size() < grids)
      append_grid(f, rng, grids - set.rays.size(), set.rays);
    while (set.rays.size() < count)
      set.rays.push_back(random_ray(f, box, rng));
  } else {
    const MeshBvh bvh(mesh);  // only to keep the strokes over the mesh
    const std::size_t strokes = (count + kStrokeSamples - 1) / kStrokeSamples;
    for (std::size_t i = 0; i < strokes; ++i) {
      set.strokes.push_back(random_stroke(mesh, bvh, f, rng));
      const CameraRays camera(set.strokes.back().camera);
      for (const auto& p : set.strokes.back().points)
        set.rays.push_back(camera.ray(p[0], p[1]).to_float());
    }
  }
  return set;
}

std::vector<Ray> make_edge_rays(const TriangleMesh& mesh, std::size_t count, std::uint64_t seed) {
  std::vector<Ray> rays;
  const std::size_t n = mesh.triangle_count();
  if (n == 0) return rays;
  Rng rng(seed);
  // Candidate edges of random triangles, then one pass over the mesh for their neighbours.
  auto key = [](std::uint32_t a, std::uint32_t b) {
    return (std::uint64_t(std::min(a, b)) << 32) | std::max(a, b);
  };
  struct Edge {
    std::uint32_t a, b, first, second = ~0u;
    int uses = 0;
  };
  std::unordered_map<std::uint64_t, Edge> edges;
  for (std::size_t i = 0; i < 2 * count; ++i) {
    const auto k = static_cast<std::uint32_t>(rng() % n);
    if (!triangle_usable(mesh, k)) continue;
    const int j = static_cast<int>(rng() % 3);
    const auto& t = mesh.triangles[k];
    edges.emplace(key(t[j], t[(j + 1) % 3]), Edge{t[j], t[(j + 1) % 3], ~0u});
  }
  for (std::uint32_t k = 0; k < n; ++k) {
    const auto& t = mesh.triangles[k];
    for (int j = 0; j < 3; ++j) {
      auto it = edges.find(key(t[j], t[(j + 1) % 3]));
      if (it == edges.end()) continue;
      Edge& e = it->second;
      if (e.uses == 0) e.first = k;
      if (e.uses == 1) e.second = k;
      ++e.uses;
    }
  }
  const Frame f = frame_of(mesh);
  auto p = [&](std::uint32_t i) { return Vec3d(mesh.positions[i]); };
  for (const auto& [unused, e] : edges) {
    if (rays.size() >= count) break;
    if (e.uses != 2 || !triangle_usable(mesh, e.first) || !triangle_usable(mesh, e.second))
      continue;
    const auto& t1 = mesh.triangles[e.first];
    const auto& t2 = mesh.triangles[e.second];
    const Vec3d n1 = normalize(cross(p(t1[1]) - p(t1[0]), p(t1[2]) - p(t1[0])));
    const Vec3d n2 = normalize(cross(p(t2[1]) - p(t2[0]), p(t2[2]) - p(t2[0])));
    Vec3d d = n1 + n2;
    if (length(d) < 1e-3) continue;
    d = -normalize(normalize(d) + random_unit(rng) * 0.3);
    // Both triangles face the ray the same way: no fold, so the edge's interior is covered.
    if (dot(d, n1) > -0.2 || dot(d, n2) > -0.2) continue;
    const double s = uniform(rng, 0.1, 0.9);
    const Vec3d target = p(e.a) + (p(e.b) - p(e.a)) * s;
    const Ray ray = RayD{target - d * (1.5 * f.radius), d}.to_float();
    const Vec3d o(ray.origin), dir(ray.direction);
    if (!hits_exactly(o, dir, p(t1[0]), p(t1[1]), p(t1[2])) &&
        !hits_exactly(o, dir, p(t2[0]), p(t2[1]), p(t2[2])))
      continue;
    rays.push_back(ray);
  }
  return rays;
}

}  // namespace sketch::bench
