// SPDX-License-Identifier: BSD-3-Clause
#include "sketch/strokes/scene.h"

#include "sketch/geodesics/mesh_point.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <mutex>
#include <stdexcept>
#include <string>
#include <vector>

namespace sketch {

struct Scene::AdjacencyCache {
  std::once_flag once;
  MeshAdjacency adjacency;
};

bool SurfaceFilter::allows(int surface, SurfaceKind kind) const {
  if (kind == SurfaceKind::mesh && !meshes) return false;
  if (kind == SurfaceKind::plane && !planes) return false;
  return only.empty() || std::find(only.begin(), only.end(), surface) != only.end();
}

int Scene::add_mesh(std::shared_ptr<const TriangleMesh> mesh, const AffineTransform& transform,
                    const MeshBvh::Options& options) {
  if (!mesh) throw std::invalid_argument("Scene::add_mesh: no mesh");
  auto bvh = std::make_shared<const MeshBvh>(*mesh, options);
  return add_mesh(std::move(mesh), std::move(bvh), transform);
}

int Scene::add_mesh(std::shared_ptr<const TriangleMesh> mesh, std::shared_ptr<const MeshBvh> bvh,
                    const AffineTransform& transform) {
  if (!mesh || !bvh) throw std::invalid_argument("Scene::add_mesh: no mesh or no BVH");
  if (&bvh->mesh() != mesh.get())
    throw std::invalid_argument("Scene::add_mesh: the BVH was built over another mesh");
  surfaces_.push_back(mesh_surface(std::move(mesh), std::move(bvh), transform));
  return surface_count() - 1;
}

Scene::Surface Scene::mesh_surface(std::shared_ptr<const TriangleMesh> mesh,
                                   std::shared_ptr<const MeshBvh> bvh,
                                   const AffineTransform& transform) {
  const AffineTransform placement = transform * AffineTransform::translation(mesh->origin);
  const AffineTransform inverse = placement.inverse();  // throws for a singular transform
  Surface s{};
  s.kind = SurfaceKind::mesh;
  s.mesh = std::move(mesh);
  s.bvh = std::move(bvh);
  s.transform = transform;
  s.placement = placement;
  s.inverse = inverse;
  s.adjacency = std::make_shared<AdjacencyCache>();
  return s;
}

int Scene::add_plane(const DrawingPlane& plane) {
  if (!is_finite(plane.normal) || !is_finite(plane.point) || dot(plane.normal, plane.normal) == 0)
    throw std::invalid_argument("Scene::add_plane: the plane needs a finite point and normal");
  Surface s{SurfaceKind::plane, nullptr, nullptr, {}, {}, {}, plane, nullptr};
  surfaces_.push_back(std::move(s));
  return surface_count() - 1;
}

const Scene::Surface& Scene::at(int surface) const {
  if (surface < 0 || surface >= surface_count())
    throw std::out_of_range("Scene: no surface " + std::to_string(surface));
  return surfaces_[static_cast<std::size_t>(surface)];
}

const TriangleMesh& Scene::mesh(int surface) const {
  const Surface& s = at(surface);
  if (s.kind != SurfaceKind::mesh)
    throw std::invalid_argument("Scene: surface " + std::to_string(surface) + " is a plane");
  return *s.mesh;
}

const DrawingPlane& Scene::plane(int surface) const {
  const Surface& s = at(surface);
  if (s.kind != SurfaceKind::plane)
    throw std::invalid_argument("Scene: surface " + std::to_string(surface) + " is a mesh");
  return s.plane;
}

void Scene::set_plane(int surface, const DrawingPlane& plane) {
  (void)this->plane(surface);
  surfaces_[static_cast<std::size_t>(surface)].plane = plane;
}

void Scene::set_transform(int surface, const AffineTransform& transform) {
  (void)mesh(surface);
  Surface& s = surfaces_[static_cast<std::size_t>(surface)];
  std::shared_ptr<AdjacencyCache> adjacency = s.adjacency;  // the mesh is the same
  s = mesh_surface(s.mesh, s.bvh, transform);               // throws before changing anything
  s.adjacency = std::move(adjacency);
}

const MeshAdjacency& Scene::adjacency(int surface) const {
  (void)mesh(surface);
  const Surface& s = surfaces_[static_cast<std::size_t>(surface)];
  AdjacencyCache& cache = *s.adjacency;
  std::call_once(cache.once, [&] { cache.adjacency = MeshAdjacency(*s.mesh); });
  return cache.adjacency;
}

Ray Scene::local_ray(const Surface& s, const RayD& ray, double t_max) {
  // The direction is moved without normalising, so t means the same in both frames.
  const RayD local{s.inverse.apply_point(ray.origin), s.inverse.apply_vector(ray.direction)};
  Ray r = local.to_float();
  if (std::isfinite(t_max)) r.t_max = static_cast<float>(t_max);
  return r;
}

std::optional<SurfaceHit> Scene::intersect(const RayD& ray, const SurfaceFilter& filter) const {
  std::optional<SurfaceHit> hit;
  intersect_all(std::span(&ray, 1), std::span(&hit, 1), filter);
  return hit;
}

void Scene::intersect_all(std::span<const RayD> rays, std::span<std::optional<SurfaceHit>> out,
                          const SurfaceFilter& filter) const {
  const std::size_t n = rays.size();
  for (std::size_t k = 0; k < n; ++k)
    out[k].reset();
  // The best t so far of each ray bounds its search on the surfaces after.
  auto best_t = [&](std::size_t k) {
    return out[k] ? out[k]->t : std::numeric_limits<double>::infinity();
  };
  std::vector<Ray> local;
  std::vector<std::optional<MeshHit>> mesh_hits;
  for (int i = 0; i < surface_count(); ++i) {
    const Surface& s = surfaces_[static_cast<std::size_t>(i)];
    if (!filter.allows(i, s.kind)) continue;
    if (s.kind == SurfaceKind::plane) {
      for (std::size_t k = 0; k < n; ++k) {
        const auto t = intersect_plane(rays[k], s.plane);
        if (!t || !(*t < best_t(k))) continue;
        SurfaceHit h;
        h.surface = i;
        h.t = *t;
        h.point = rays[k].at(*t);
        h.normal = normalize(s.plane.normal);
        out[k] = h;
      }
      continue;
    }
    auto take = [&](std::size_t k, const std::optional<MeshHit>& m) {
      if (!m || !(m->t < best_t(k))) return;
      SurfaceHit h = world_hit(*s.mesh, {m->triangle, m->b1, m->b2}, s.placement, i);
      h.t = m->t;
      out[k] = h;
    };
    // A mesh: one ray alone as such (no buffers), several in packets (a stroke's rays share
    // the eye).
    if (n == 1) {
      take(0, s.bvh->closest_hit(local_ray(s, rays[0], best_t(0))));
      continue;
    }
    local.resize(n);
    mesh_hits.resize(n);
    for (std::size_t k = 0; k < n; ++k)
      local[k] = local_ray(s, rays[k], best_t(k));
    s.bvh->closest_hits_coherent(local, mesh_hits);
    for (std::size_t k = 0; k < n; ++k)
      take(k, mesh_hits[k]);
  }
  for (std::size_t k = 0; k < n; ++k)
    if (out[k] && dot(out[k]->normal, rays[k].direction) > 0) out[k]->normal = -out[k]->normal;
}

std::optional<SurfaceHit> Scene::reattach(const SurfaceHit& hit) const {
  if (hit.surface < 0 || hit.surface >= surface_count()) return std::nullopt;
  const Surface& s = surfaces_[static_cast<std::size_t>(hit.surface)];
  if (s.kind != SurfaceKind::mesh) return std::nullopt;
  if (hit.triangle < 0 || static_cast<std::size_t>(hit.triangle) >= s.mesh->triangle_count())
    return std::nullopt;
  SurfaceHit h = world_hit(*s.mesh, {hit.triangle, hit.b1, hit.b2}, s.placement, hit.surface);
  h.t = hit.t;
  return h;
}

}  // namespace sketch
