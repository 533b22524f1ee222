// SPDX-License-Identifier: GPL-3.0-or-later
#include "scan_loading.h"

#include <vtkFloatArray.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>

#include <chrono>
#include <cmath>
#include <vector>

#include "common/mesh_loader.h"
#include "common/vtk_mesh_adapter.h"

namespace sketch::gui {
namespace {

double ms_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
      .count();
}

/// What vtkPolyDataNormals gives with splitting and consistency off: each vertex's normal is
/// the normalised sum of the unit normals of its triangles, in the file's winding (one VTK
/// point per mesh vertex, the triangles as they are). Computed here rather than by the filter,
/// whose VTK 9.1 loops mostly ignore AbortExecute, so that Cancel stops it too; triangles with
/// a non-finite vertex add nothing (the filter would spread the NaN to their neighbours).
vtkSmartPointer<vtkFloatArray> point_normals(const TriangleMesh& mesh, const CancelToken* cancel) {
  CancelPoll poll(cancel);
  std::vector<Vec3d> sum(mesh.positions.size(), Vec3d{0, 0, 0});
  for (const auto& t : mesh.triangles) {
    poll.tick();
    const Vec3d a(mesh.positions[t[0]]), b(mesh.positions[t[1]]), c(mesh.positions[t[2]]);
    const Vec3d n = cross(b - a, c - a);
    const double len = length(n);
    if (!(len > 0) || !std::isfinite(len)) continue;  // degenerate, or NaN/infinite vertices
    for (std::uint32_t v : t)
      sum[v] += n / len;
  }
  auto normals = vtkSmartPointer<vtkFloatArray>::New();
  normals->SetName("Normals");
  normals->SetNumberOfComponents(3);
  normals->SetNumberOfTuples(static_cast<vtkIdType>(sum.size()));
  float* out = normals->GetPointer(0);
  for (const Vec3d& s : sum) {
    poll.tick();
    const double len = length(s);
    const Vec3d n = len > 0 ? s / len : s;
    *out++ = static_cast<float>(n.x);
    *out++ = static_cast<float>(n.y);
    *out++ = static_cast<float>(n.z);
  }
  return normals;
}

}  // namespace

LoadedScan load_scan(const std::string& path, const CancelToken* cancel,
                     const std::function<void(LoadStage)>& stage) {
  auto enter = [&](LoadStage s) {
    throw_if_cancelled(cancel);
    if (stage) stage(s);
  };
  LoadedScan scan;
  scan.path = path;
  enter(LoadStage::reading);
  auto start = std::chrono::steady_clock::now();
  app::LoadedMesh loaded = app::load_mesh(path, cancel);
  scan.load_ms = ms_since(start);
  scan.warning = loaded.report.warning();

  enter(LoadStage::indexing);
  auto mesh = std::make_shared<TriangleMesh>(std::move(loaded.mesh));
  start = std::chrono::steady_clock::now();
  MeshBvh::Options options;
  options.cancel = cancel;
  scan.bvh = std::make_shared<MeshBvh>(*mesh, options);
  scan.build_ms = ms_since(start);
  scan.mesh = mesh;

  enter(LoadStage::preparing_view);
  vtkSmartPointer<vtkPolyData> surface = app::to_poly_data(*mesh, cancel);
  surface->GetPointData()->SetNormals(point_normals(*mesh, cancel));
  throw_if_cancelled(cancel);
  scan.surface = surface;
  return scan;
}

}  // namespace sketch::gui
