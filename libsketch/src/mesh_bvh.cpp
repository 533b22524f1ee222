#include "sketch/mesh_bvh.h"

#include <vector>

#include "sketch/triangle.h"

namespace sketch {
namespace {

Bvh build_for(const TriangleMesh& mesh, const MeshBvh::Options& options) {
  const std::size_t n = mesh.triangle_count();
  std::vector<BBox> boxes(n);
  std::vector<Vec3f> centers(n);
  for (std::size_t k = 0; k < n; ++k) {
    if (!triangle_usable(mesh, k)) continue;  // an empty box keeps it out of the tree
    boxes[k] = mesh.triangle_bounds(k);
    centers[k] = boxes[k].center();
  }
  return options.builder == BvhBuilder::median ? build_median(boxes, centers, options.median)
                                               : build_sah(boxes, centers, options.sah);
}

}  // namespace

MeshBvh::MeshBvh(const TriangleMesh& mesh, const Options& options)
    : mesh_(&mesh), options_(options), bvh_(build_for(mesh, options)) {}

std::optional<MeshHit> MeshBvh::closest_hit(const Ray& ray) const {
  const WatertightRay wr(ray);
  MeshHit best{ray.t_max, 0, 0, 0};
  bool found = false;
  const auto& tris = mesh_->triangles;
  const auto& pos = mesh_->positions;
  traverse_closest(bvh_, ray, [&](std::uint32_t first, std::uint32_t count, float t_max) {
    for (std::uint32_t i = first; i < first + count; ++i) {
      const std::uint32_t k = bvh_.primitive_indices[i];
      TriangleHit h;
      if (intersect_watertight(wr, pos[tris[k][0]], pos[tris[k][1]], pos[tris[k][2]], ray.t_min,
                               t_max, h)) {
        t_max = h.t;
        best = {h.t, k, h.b1, h.b2};
        found = true;
      }
    }
    return t_max;
  });
  if (!found) return std::nullopt;
  return best;
}

bool MeshBvh::any_hit(const Ray& ray) const {
  const WatertightRay wr(ray);
  const auto& tris = mesh_->triangles;
  const auto& pos = mesh_->positions;
  return traverse_any(bvh_, ray, [&](std::uint32_t first, std::uint32_t count) {
    for (std::uint32_t i = first; i < first + count; ++i) {
      const std::uint32_t k = bvh_.primitive_indices[i];
      TriangleHit h;
      if (intersect_watertight(wr, pos[tris[k][0]], pos[tris[k][1]], pos[tris[k][2]], ray.t_min,
                               ray.t_max, h))
        return true;
    }
    return false;
  });
}

BvhStats MeshBvh::stats() const {
  if (options_.builder == BvhBuilder::sah)
    return bvh_.stats(options_.sah.traversal_cost, options_.sah.intersection_cost);
  return bvh_.stats();
}

std::optional<MeshHit> closest_hit_brute_force(const TriangleMesh& mesh, const Ray& ray) {
  const WatertightRay wr(ray);
  std::optional<MeshHit> best;
  float t_max = ray.t_max;
  for (std::uint32_t k = 0; k < mesh.triangle_count(); ++k) {
    if (!triangle_usable(mesh, k)) continue;
    const auto& t = mesh.triangles[k];
    TriangleHit h;
    if (intersect_watertight(wr, mesh.positions[t[0]], mesh.positions[t[1]], mesh.positions[t[2]],
                             ray.t_min, t_max, h)) {
      t_max = h.t;
      best = MeshHit{h.t, k, h.b1, h.b2};
    }
  }
  return best;
}

}  // namespace sketch
