#include "common/vtk_mesh_adapter.h"

#include <vtkCellArray.h>
#include <vtkCellArrayIterator.h>
#include <vtkFloatArray.h>
#include <vtkIdTypeArray.h>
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

vtkSmartPointer<vtkPolyData> to_poly_data(const TriangleMesh& mesh, const CancelToken* cancel) {
  CancelPoll poll(cancel);
  vtkNew<vtkFloatArray> xyz;
  xyz->SetNumberOfComponents(3);
  xyz->SetNumberOfTuples(static_cast<vtkIdType>(mesh.positions.size()));
  float* out = xyz->GetPointer(0);
  for (const Vec3f& p : mesh.positions) {
    poll.tick();
    *out++ = p.x;
    *out++ = p.y;
    *out++ = p.z;
  }
  vtkNew<vtkPoints> points;
  points->SetData(xyz);
  // The cells as offsets and connectivity, written in place (InsertNextCell per triangle is
  // several times slower on a scan of millions of triangles).
  const auto n = static_cast<vtkIdType>(mesh.triangles.size());
  vtkNew<vtkIdTypeArray> offsets, connectivity;
  offsets->SetNumberOfValues(n + 1);
  connectivity->SetNumberOfValues(3 * n);
  vtkIdType* ids = connectivity->GetPointer(0);
  for (vtkIdType k = 0; k < n; ++k) {
    poll.tick();
    const auto& t = mesh.triangles[static_cast<std::size_t>(k)];
    offsets->SetValue(k, 3 * k);
    ids[3 * k] = t[0];
    ids[3 * k + 1] = t[1];
    ids[3 * k + 2] = t[2];
  }
  offsets->SetValue(n, 3 * n);
  vtkNew<vtkCellArray> polys;
  polys->SetData(offsets, connectivity);
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  poly->SetPoints(points);
  poly->SetPolys(polys);
  return poly;
}

}  // namespace sketch::app
