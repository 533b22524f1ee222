// SPDX-License-Identifier: GPL-3.0-or-later
#include "sketch_vtk/mesh_adapter.h"

#include <vtkFloatArray.h>
#include <vtkIdTypeArray.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <array>

namespace sketch_vtk {

using sketch::TriangleMesh;

TriangleMesh to_triangle_mesh(vtkPolyData* poly, std::vector<vtkIdType>* triangle_cells) {
  TriangleMesh mesh;
  if (triangle_cells) triangle_cells->clear();
  vtkPoints* points = poly ? poly->GetPoints() : nullptr;
  const vtkIdType np = points ? points->GetNumberOfPoints() : 0;
  std::vector<sketch::Vec3d> world(static_cast<std::size_t>(np));
  for (vtkIdType i = 0; i < np; ++i) {
    double p[3];
    points->GetPoint(i, p);
    world[static_cast<std::size_t>(i)] = {p[0], p[1], p[2]};
  }
  sketch::set_world_positions(mesh, world);
  if (!poly) return mesh;
  vtkIdType cell = poly->GetNumberOfVerts() + poly->GetNumberOfLines();
  // Each cell's triangles are named after it, however many it gave.
  auto next_cell = [&] {
    if (triangle_cells) triangle_cells->resize(mesh.triangles.size(), cell);
    ++cell;
  };
  std::vector<std::uint32_t> ids;
  for_each_cell(poly->GetPolys(), [&](vtkIdType n, const vtkIdType* pts) {
    ids.assign(pts, pts + n);
    mesh.add_polygon(ids.data(), ids.size());
    next_cell();
  });
  for_each_cell(poly->GetStrips(), [&](vtkIdType n, const vtkIdType* pts) {
    for (vtkIdType i = 2; i < n; ++i) {
      // Alternate the winding so every strip triangle faces the same way.
      const auto a = static_cast<std::uint32_t>(pts[i - 2]);
      const auto b = static_cast<std::uint32_t>(pts[i - 1]);
      const auto c = static_cast<std::uint32_t>(pts[i]);
      mesh.triangles.push_back(i % 2 == 0 ? std::array{a, b, c} : std::array{b, a, c});
    }
    next_cell();
  });
  return mesh;
}

vtkSmartPointer<vtkPolyData> to_poly_data(const TriangleMesh& mesh,
                                          const sketch::CancelToken* cancel) {
  sketch::CancelPoll poll(cancel);
  vtkNew<vtkFloatArray> xyz;
  xyz->SetNumberOfComponents(3);
  xyz->SetNumberOfTuples(static_cast<vtkIdType>(mesh.positions.size()));
  float* out = xyz->GetPointer(0);
  for (const sketch::Vec3f& p : mesh.positions) {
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

}  // namespace sketch_vtk
