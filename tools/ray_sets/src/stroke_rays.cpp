// SPDX-License-Identifier: GPL-3.0-or-later
// Stroke rays: one camera per stroke, its samples along a smooth curve over the mesh.
#include <algorithm>
#include <cmath>
#include <numbers>

#include "ray_sets/ray_set.h"
#include "sampling.h"

namespace sketch::rays {
namespace {

/// A random walk of 1.5 px steps whose heading turns smoothly, and turns away when the next
/// sample would leave the mesh or the viewport. It starts at a triangle's centroid that the
/// camera sees (or the viewport's centre).
ScreenStroke random_stroke(const MeshBvh& bvh, const detail::Sphere& sphere, detail::Sampler& s) {
  const TriangleMesh& mesh = bvh.mesh();
  ScreenStroke stroke;
  stroke.camera = detail::random_camera(sphere, s);
  const Camera& cam = stroke.camera;
  auto on_mesh = [&](double x, double y) {
    if (x < 0 || y < 0 || x > cam.viewport_width || y > cam.viewport_height) return false;
    return bvh.any_hit(cam.ray(x, y).to_float());
  };
  double x = cam.viewport_width / 2, y = cam.viewport_height / 2;
  for (int attempt = 0; attempt < 100; ++attempt) {
    const auto& t = mesh.triangles[s.index(mesh.triangle_count())];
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
  double heading = s.uniform(0, 2 * std::numbers::pi);
  double turn = 0;
  constexpr double kStep = 1.5;
  stroke.points.reserve(kStrokeSamples);
  for (std::size_t i = 0; i < kStrokeSamples; ++i) {
    stroke.points.push_back({x, y});
    turn = std::clamp(turn + s.uniform(-0.02, 0.02), -0.06, 0.06);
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
  return stroke;
}

}  // namespace

void append_rays(const ScreenStroke& stroke, std::vector<Ray>& out) {
  const CameraRays camera(stroke.camera);
  for (const auto& p : stroke.points)
    out.push_back(camera.ray(p[0], p[1]).to_float());
}

RaySet stroke_rays(const MeshBvh& bvh, std::size_t count, std::uint64_t seed) {
  RaySet set;
  set.kind = RayKind::stroke;
  if (bvh.mesh().triangle_count() == 0) return set;
  detail::Sampler s(seed);
  const detail::Sphere sphere = detail::bounding_sphere(bvh.mesh());
  const std::size_t strokes = (count + kStrokeSamples - 1) / kStrokeSamples;
  set.rays.reserve(strokes * kStrokeSamples);
  for (std::size_t i = 0; i < strokes; ++i) {
    set.strokes.push_back(random_stroke(bvh, sphere, s));
    append_rays(set.strokes.back(), set.rays);
  }
  return set;
}

RaySet stroke_rays(const TriangleMesh& mesh, std::size_t count, std::uint64_t seed) {
  if (mesh.triangle_count() == 0 || count == 0) {
    RaySet empty;
    empty.kind = RayKind::stroke;
    return empty;
  }
  const MeshBvh bvh(mesh);  // only to keep the strokes over the mesh
  return stroke_rays(bvh, count, seed);
}

}  // namespace sketch::rays
