// SPDX-License-Identifier: GPL-3.0-or-later
#include "sketch_parallel.h"

#include <vtkMultiProcessController.h>

#include <algorithm>
#include <array>
#include <map>

namespace sketchpv {

vtkMultiProcessController* parallel_controller() {
  vtkMultiProcessController* c = vtkMultiProcessController::GetGlobalController();
  return c && c->GetNumberOfProcesses() > 1 ? c : nullptr;
}

std::int64_t exclusive_offset(vtkMultiProcessController* controller, std::int64_t count) {
  if (!controller) return 0;
  const int n = controller->GetNumberOfProcesses();
  std::vector<vtkIdType> counts(static_cast<std::size_t>(n));
  const vtkIdType mine = count;
  controller->AllGather(&mine, counts.data(), 1);
  std::int64_t offset = 0;
  for (int r = 0; r < controller->GetLocalProcessId(); ++r)
    offset += counts[static_cast<std::size_t>(r)];
  return offset;
}

SurfacePiece globally_numbered(vtkMultiProcessController* controller, const SurfacePiece& local,
                               bool has_global_ids) {
  SurfacePiece piece = local;
  const std::int64_t offset = exclusive_offset(controller, static_cast<std::int64_t>(local.size()));
  if (!has_global_ids)
    for (std::int64_t& id : piece.global_ids)
      id += offset;
  return piece;
}

int first_rank_with(vtkMultiProcessController* controller, bool has) {
  if (!controller) return has ? 0 : -1;
  const int n = controller->GetNumberOfProcesses();
  std::vector<int> all(static_cast<std::size_t>(n));
  const int mine = has ? 1 : 0;
  controller->AllGather(&mine, all.data(), 1);
  for (int r = 0; r < n; ++r)
    if (all[static_cast<std::size_t>(r)]) return r;
  return -1;
}

SurfacePiece gather_triangles(vtkMultiProcessController* controller, const SurfacePiece& local,
                              const std::vector<std::uint32_t>& chosen) {
  // Each triangle travels as 10 doubles: its global id (exact below 2^53) and its three
  // vertices in order, in world coordinates (each rank's piece has its own origin).
  constexpr int kWidth = 10;
  std::vector<double> send;
  send.reserve(chosen.size() * kWidth);
  for (const std::uint32_t k : chosen) {
    send.push_back(static_cast<double>(local.global_ids[k]));
    for (const std::uint32_t v : local.mesh->triangles[k]) {
      const sketch::Vec3d p = local.mesh->world_position(v);
      send.insert(send.end(), {p.x, p.y, p.z});
    }
  }
  std::vector<double> all = send;
  if (controller) {
    const int n = controller->GetNumberOfProcesses();
    std::vector<vtkIdType> lengths(static_cast<std::size_t>(n)), offsets(lengths.size());
    const vtkIdType length = static_cast<vtkIdType>(send.size());
    controller->AllGather(&length, lengths.data(), 1);
    vtkIdType total = 0;
    for (std::size_t r = 0; r < lengths.size(); ++r) {
      offsets[r] = total;
      total += lengths[r];
    }
    all.assign(static_cast<std::size_t>(total), 0.0);
    controller->AllGatherV(send.data(), all.data(), length, lengths.data(), offsets.data());
  }
  // Sorted by global id, each triangle once (a triangle several ranks hold is the same one).
  std::map<std::int64_t, std::array<sketch::Vec3d, 3>> triangles;
  for (std::size_t i = 0; i + kWidth <= all.size(); i += kWidth) {
    std::array<sketch::Vec3d, 3> v;
    for (int j = 0; j < 3; ++j)
      v[static_cast<std::size_t>(j)] = {all[i + 1 + 3 * j], all[i + 2 + 3 * j], all[i + 3 + 3 * j]};
    triangles.emplace(static_cast<std::int64_t>(all[i]), v);
  }
  SurfacePiece out;
  std::vector<sketch::Vec3d> world;
  world.reserve(3 * triangles.size());
  for (const auto& [id, v] : triangles) {
    const auto base = static_cast<std::uint32_t>(world.size());
    world.insert(world.end(), v.begin(), v.end());
    out.mesh->triangles.push_back({base, base + 1, base + 2});
    out.global_ids.push_back(id);
  }
  sketch::set_world_positions(*out.mesh, world);
  return out;
}

QueryPiece query_piece(
    vtkMultiProcessController* controller, const CachedSurface& surface,
    const std::function<std::vector<std::uint32_t>(const sketch::Scene&)>& candidates) {
  if (!controller) return {surface.piece, surface.bvh};
  const SurfacePiece local = globally_numbered(controller, surface.piece, surface.has_global_ids);
  std::vector<std::uint32_t> chosen;
  if (surface.bvh) {
    sketch::Scene own;
    own.add_mesh(local.mesh, surface.bvh);
    chosen = candidates(own);
    std::sort(chosen.begin(), chosen.end());
    chosen.erase(std::unique(chosen.begin(), chosen.end()), chosen.end());
  }
  QueryPiece out{gather_triangles(controller, local, chosen), nullptr};
  if (out.piece.size() > 0) out.bvh = std::make_shared<const sketch::MeshBvh>(*out.piece.mesh);
  return out;
}

}  // namespace sketchpv
