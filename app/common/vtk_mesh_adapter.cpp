#include "common/vtk_mesh_adapter.h"

#include <vtkCellArray.h>
#include <vtkCellArrayIterator.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <vector>

namespace sketch::app {

TriangleMesh to_triangle_mesh(vtkPolyData* poly) {
  TriangleMesh mesh;
  vtkPoints* points = poly->GetPoints();
  const vtkIdType np = points ? points->GetNumberOfPoints() : 0;
  std::vector<Vec3d> world(static_cast<std::size_t>(np));
  for (vtkIdType i = 0; i < np; ++i) {
    double p[3];
    points->GetPoint(i, p);
    world[static_cast<std::size_t>(i)] = {p[0], p[1], p[2]};
  }
  set_world_positions(mesh, world);
  std::vector<std::uint32_t> ids;
  if (vtkCellArray* polys = poly->GetPolys()) {
    auto it = vtk::TakeSmartPointer(polys->NewIterator());
    for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell()) {
      vtkIdType n;
      const vtkIdType* pts;
      it->GetCurrentCell(n, pts);
      ids.assign(pts, pts + n);
      mesh.add_polygon(ids.data(), ids.size());
    }
  }
  if (vtkCellArray* strips = poly->GetStrips()) {
    auto it = vtk::TakeSmartPointer(strips->NewIterator());
    for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell()) {
      vtkIdType n;
      const vtkIdType* pts;
      it->GetCurrentCell(n, pts);
      for (vtkIdType i = 2; i < n; ++i) {
        // Alternate the winding so every strip triangle faces the same way.
        const auto a = static_cast<std::uint32_t>(pts[i - 2]);
        const auto b = static_cast<std::uint32_t>(pts[i - 1]);
        const auto c = static_cast<std::uint32_t>(pts[i]);
        mesh.triangles.push_back(i % 2 == 0 ? std::array{a, b, c} : std::array{b, a, c});
      }
    }
  }
  return mesh;
}

vtkSmartPointer<vtkPolyData> to_poly_data(const TriangleMesh& mesh) {
  vtkNew<vtkPoints> points;
  points->SetDataTypeToFloat();
  points->SetNumberOfPoints(static_cast<vtkIdType>(mesh.positions.size()));
  for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
    const Vec3f& p = mesh.positions[i];
    points->SetPoint(static_cast<vtkIdType>(i), p.x, p.y, p.z);
  }
  vtkNew<vtkCellArray> polys;
  polys->AllocateExact(static_cast<vtkIdType>(mesh.triangles.size()),
                       static_cast<vtkIdType>(3 * mesh.triangles.size()));
  for (const auto& t : mesh.triangles) {
    const vtkIdType ids[3] = {t[0], t[1], t[2]};
    polys->InsertNextCell(3, ids);
  }
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  poly->SetPoints(points);
  poly->SetPolys(polys);
  return poly;
}

}  // namespace sketch::app
