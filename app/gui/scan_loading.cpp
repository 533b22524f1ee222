#include "scan_loading.h"

#include <vtkPolyData.h>
#include <vtkPolyDataNormals.h>

#include <chrono>
#include <stdexcept>

#include "common/mesh_loader.h"
#include "common/vtk_mesh_adapter.h"

namespace sketch::gui {
namespace {

double ms_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
      .count();
}

void check(const std::atomic<bool>* cancelled) {
  if (cancelled && *cancelled) throw std::runtime_error("cancelled");
}

}  // namespace

LoadedScan load_scan(const std::string& path, const std::atomic<bool>* cancelled) {
  LoadedScan scan;
  scan.path = path;
  auto start = std::chrono::steady_clock::now();
  app::LoadedMesh loaded = app::load_mesh(path);
  scan.load_ms = ms_since(start);
  scan.warning = loaded.report.warning();
  check(cancelled);

  auto mesh = std::make_shared<TriangleMesh>(std::move(loaded.mesh));
  start = std::chrono::steady_clock::now();
  scan.bvh = std::make_shared<MeshBvh>(*mesh);
  scan.build_ms = ms_since(start);
  scan.mesh = mesh;
  check(cancelled);

  vtkNew<vtkPolyDataNormals> normals;
  normals->SetInputData(app::to_poly_data(*mesh));
  normals->SplittingOff();    // keep one VTK point per mesh vertex
  normals->ConsistencyOff();  // and the file's triangle order and winding
  normals->ComputeCellNormalsOff();
  normals->Update();
  scan.surface = normals->GetOutput();
  return scan;
}

}  // namespace sketch::gui
