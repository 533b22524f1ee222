// SPDX-License-Identifier: GPL-3.0-or-later
// VTK adapters: vtkStaticCellLocator and vtkOBBTree, closest hit by IntersectWithLine over a
// finite segment long enough to cross the whole mesh (the ray's t is rescaled from it).
#include <vtkAbstractCellLocator.h>
#include <vtkGenericCell.h>
#include <vtkNew.h>
#include <vtkOBBTree.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkStaticCellLocator.h>

#include <cmath>

#include "bench/engine_factories.h"
#include "common/vtk_mesh_adapter.h"

namespace sketch::bench {
namespace {

class VtkEngine final : public Engine {
 public:
  explicit VtkEngine(VtkLocator kind) : kind_(kind) {}

  void build(const TriangleMesh& mesh, int) override {
    release();
    poly_ = app::to_poly_data(mesh);
    if (kind_ == VtkLocator::static_cell) {
      auto l = vtkSmartPointer<vtkStaticCellLocator>::New();
      l->SetNumberOfCellsPerNode(8);
      locator_ = l;
    } else {
      locator_ = vtkSmartPointer<vtkOBBTree>::New();
    }
    locator_->SetDataSet(poly_);
    locator_->BuildLocator();
    const BBox b = mesh.bounds();
    const Vec3f d = b.diagonal();
    center_ = Vec3d(b.center());
    radius_ = 0.5 * std::sqrt(double(d.x) * d.x + double(d.y) * d.y + double(d.z) * d.z);
  }

  // vtkStaticCellLocator's queries with a caller-owned cell are thread-safe, vtkOBBTree's
  // keep state in the tree.
  bool thread_safe() const override { return kind_ == VtkLocator::static_cell; }

  void cast(std::span<const Ray> rays, std::span<CastResult> out) const override {
    vtkNew<vtkGenericCell> cell;
    for (std::size_t i = 0; i < rays.size(); ++i) {
      const Vec3d o(rays[i].origin);
      const Vec3d dir(rays[i].direction);
      const double dlen = length(dir);
      // From the origin to past the far side of the mesh's bounding sphere.
      const double reach = (length(o - center_) + radius_) * 1.01 + radius_ * 1e-3;
      const double scale = reach / dlen;  // segment parameter 1 <-> ray t = scale
      const Vec3d p = o + dir * scale;
      const double p1[3] = {o.x, o.y, o.z};
      const double p2[3] = {p.x, p.y, p.z};
      double t = 0, x[3], pcoords[3];
      int sub = 0;
      vtkIdType cell_id = -1;
      const int hit = locator_->IntersectWithLine(p1, p2, 0.0, t, x, pcoords, sub, cell_id, cell);
      CastResult& r = out[i];
      r.hit = hit != 0 && cell_id >= 0;
      r.t = r.hit ? static_cast<float>(t * scale) : -1.0f;
      r.triangle = r.hit ? static_cast<std::uint32_t>(cell_id) : 0;
    }
  }

  // VTK has no memory query for its locators: reported as unknown.
  std::size_t bytes() const override { return 0; }

  void release() override {
    locator_ = nullptr;
    poly_ = nullptr;
  }

 private:
  VtkLocator kind_;
  vtkSmartPointer<vtkPolyData> poly_;
  vtkSmartPointer<vtkAbstractCellLocator> locator_;
  Vec3d center_;
  double radius_ = 0;
};

}  // namespace

std::unique_ptr<Engine> make_vtk_engine(VtkLocator locator) {
  return std::make_unique<VtkEngine>(locator);
}

}  // namespace sketch::bench
