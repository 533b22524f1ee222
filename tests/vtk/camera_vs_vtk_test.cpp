// The camera contract checked against VTK: our rays pass through the world points VTK's own
// display-to-world conversion gives, and our closest hit is where vtkCellPicker picks.
#include <gtest/gtest.h>
#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCellPicker.h>
#include <vtkNew.h>
#include <vtkPolyDataMapper.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSphereSource.h>

#include <random>

#include "common/vtk_mesh_adapter.h"
#include "sketch/camera.h"
#include "sketch/mesh_bvh.h"

namespace sketch {
namespace {

struct VtkView {
  vtkNew<vtkRenderWindow> window;
  vtkNew<vtkRenderer> renderer;
  VtkView(int w, int h) {
    window->SetOffScreenRendering(1);
    window->SetSize(w, h);
    window->AddRenderer(renderer);
  }
};

Camera random_camera(std::mt19937& rng, bool parallel, int w, int h) {
  std::uniform_real_distribution<double> u(-1, 1);
  Camera c;
  c.position = {u(rng) * 6, u(rng) * 6, 4 + u(rng)};
  c.focal_point = {u(rng) * 0.2, u(rng) * 0.2, u(rng) * 0.2};
  c.view_up = {u(rng), 1, u(rng)};
  c.view_angle = 20 + 20 * (u(rng) + 1);
  c.parallel_projection = parallel;
  c.parallel_scale = 1 + (u(rng) + 1);
  c.viewport_width = w;
  c.viewport_height = h;
  return c;
}

void apply(const Camera& c, vtkCamera* vc) {
  vc->SetPosition(c.position.x, c.position.y, c.position.z);
  vc->SetFocalPoint(c.focal_point.x, c.focal_point.y, c.focal_point.z);
  vc->SetViewUp(c.view_up.x, c.view_up.y, c.view_up.z);
  vc->SetViewAngle(c.view_angle);
  vc->SetParallelProjection(c.parallel_projection);
  vc->SetParallelScale(c.parallel_scale);
  vc->SetClippingRange(0.01, 100);
}

Vec3d display_to_world(vtkRenderer* r, double x, double y, double z) {
  r->SetDisplayPoint(x, y, z);
  r->DisplayToWorld();
  const double* p = r->GetWorldPoint();
  return Vec3d{p[0], p[1], p[2]} / p[3];
}

double distance_to_ray(const RayD& ray, const Vec3d& p) {
  const Vec3d d = normalize(ray.direction);
  const Vec3d q = p - ray.origin;
  return length(q - d * dot(q, d));
}

TEST(CameraVsVtk, RaysPassThroughVtkDisplayToWorldPoints) {
  std::mt19937 rng(21);
  std::uniform_real_distribution<double> u(0, 1);
  for (bool parallel : {false, true}) {
    for (int i = 0; i < 50; ++i) {
      const int w = 200 + static_cast<int>(600 * u(rng)), h = 200 + static_cast<int>(400 * u(rng));
      VtkView view(w, h);
      const Camera c = random_camera(rng, parallel, w, h);
      apply(c, view.renderer->GetActiveCamera());
      for (int k = 0; k < 20; ++k) {
        // Sub-pixel display points anywhere in the viewport.
        const double x = u(rng) * w, y = u(rng) * h;
        const RayD ray = c.ray(x, y);
        for (double z : {0.0, 0.5, 0.9}) {
          const Vec3d p = display_to_world(view.renderer, x, y, z);
          ASSERT_LT(distance_to_ray(ray, p), 1e-7 * (1 + length(p - c.position)))
              << (parallel ? "parallel" : "perspective") << " camera " << i << " point " << x << ","
              << y << " depth " << z;
          // And forward along the ray, not behind the eye.
          EXPECT_GT(dot(p - ray.origin, ray.direction), 0);
        }
      }
    }
  }
}

TEST(CameraVsVtk, ClosestHitMatchesVtkCellPicker) {
  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(96);
  sphere->SetPhiResolution(64);
  sphere->SetRadius(1.0);
  sphere->Update();
  const TriangleMesh mesh = app::to_triangle_mesh(sphere->GetOutput());
  ASSERT_EQ(static_cast<vtkIdType>(mesh.triangle_count()), sphere->GetOutput()->GetNumberOfCells());
  const MeshBvh bvh(mesh);

  const int w = 640, h = 480;
  VtkView view(w, h);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(sphere->GetOutput());
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  view.renderer->AddActor(actor);

  std::mt19937 rng(22);
  std::uniform_real_distribution<double> u(0, 1);
  int compared = 0, same_cell = 0;
  for (bool parallel : {false, true}) {
    const Camera c = random_camera(rng, parallel, w, h);
    apply(c, view.renderer->GetActiveCamera());
    vtkNew<vtkCellPicker> picker;
    picker->SetTolerance(0);
    for (int k = 0; k < 300; ++k) {
      const double x = u(rng) * w, y = u(rng) * h;
      const bool vtk_hit = picker->Pick(x, y, 0, view.renderer) != 0;
      const auto ours = bvh.closest_hit(c.ray(x, y).to_float());
      const double* pp = picker->GetPickPosition();
      if (vtk_hit != ours.has_value()) {
        // Only acceptable at the silhouette, where a tolerance decides.
        ASSERT_TRUE(ours.has_value() || vtk_hit);
        const Vec3d p = vtk_hit ? Vec3d{pp[0], pp[1], pp[2]} : Vec3d(c.ray(x, y).at(ours->t));
        EXPECT_NEAR(std::abs(dot(normalize(p), normalize(c.ray(x, y).direction))), 0, 0.1);
        continue;
      }
      if (!vtk_hit) continue;
      ++compared;
      const Vec3d ours_p = c.ray(x, y).at(ours->t);
      EXPECT_LT(length(ours_p - Vec3d{pp[0], pp[1], pp[2]}), 1e-4) << x << "," << y;
      if (picker->GetCellId() == static_cast<vtkIdType>(ours->triangle)) ++same_cell;
    }
  }
  EXPECT_GT(compared, 100);
  // Picks on an edge may name either neighbour; nearly all must name the same cell.
  EXPECT_GE(same_cell, compared * 99 / 100);
}

}  // namespace
}  // namespace sketch
