// SPDX-License-Identifier: GPL-3.0-or-later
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

#include <algorithm>
#include <cmath>
#include <random>

#include "common/vtk_mesh_adapter.h"
#include "sketch/bvh/mesh_bvh.h"
#include "sketch/camera/camera.h"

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

/// A display point within `band` pixels of where VTK draws the outline of the unit sphere at the
/// origin: a point of the smooth sphere's silhouette seen from the camera, projected by VTK, then
/// moved across the outline by up to `band` pixels.
void near_outline(vtkRenderer* r, const Camera& c, std::mt19937& rng, double band, double& x,
                  double& y) {
  std::uniform_real_distribution<double> u(0, 1);
  const Vec3d view = normalize(c.focal_point - c.position);
  const Vec3d e1 = normalize(cross(view, std::abs(view.x) < 0.6 ? Vec3d{1, 0, 0} : Vec3d{0, 1, 0}));
  const Vec3d e2 = cross(view, e1);
  const double a = 2 * M_PI * u(rng);
  Vec3d p;
  if (c.parallel_projection) {
    p = e1 * std::cos(a) + e2 * std::sin(a);  // the great circle across the view
  } else {
    // Where the cone of rays from the eye touches the sphere: p . eye = 1.
    const double d = length(c.position);
    const Vec3d axis = c.position / d;
    const Vec3d f1 =
        normalize(cross(axis, std::abs(axis.x) < 0.6 ? Vec3d{1, 0, 0} : Vec3d{0, 1, 0}));
    const Vec3d f2 = cross(axis, f1);
    p = axis / d + (f1 * std::cos(a) + f2 * std::sin(a)) * std::sqrt(1 - 1 / (d * d));
  }
  auto to_display = [r](const Vec3d& w, double out[3]) {
    r->SetWorldPoint(w.x, w.y, w.z, 1);
    r->WorldToDisplay();
    r->GetDisplayPoint(out);
  };
  double edge[3], centre[3];
  to_display(p, edge);
  to_display({0, 0, 0}, centre);
  const double dx = edge[0] - centre[0], dy = edge[1] - centre[1];
  const double len = std::hypot(dx, dy);
  const double shift = band * (2 * u(rng) - 1);
  x = edge[0] + shift * dx / len;
  y = edge[1] + shift * dy / len;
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
  int compared = 0, same_cell = 0, near_samples = 0, near_hits = 0, disagreements = 0;
  for (bool parallel : {false, true}) {
    const Camera c = random_camera(rng, parallel, w, h);
    apply(c, view.renderer->GetActiveCamera());
    vtkNew<vtkCellPicker> picker;
    picker->SetTolerance(0);
    // Anywhere in the view, then within 3 pixels of the sphere's outline, where hit and miss
    // meet.
    for (int k = 0; k < 300 + 500; ++k) {
      double x = u(rng) * w, y = u(rng) * h;
      if (k >= 300) {
        near_outline(view.renderer, c, rng, 3.0, x, y);
        ++near_samples;
      }
      const bool vtk_hit = picker->Pick(x, y, 0, view.renderer) != 0;
      if (k >= 300) near_hits += vtk_hit;
      const auto ours = bvh.closest_hit(c.ray(x, y).to_float());
      const double* pp = picker->GetPickPosition();
      if (vtk_hit != ours.has_value()) {
        // Both test the same triangles, exactly where VTK's projection puts the ray: they can
        // differ only on a ray through an edge of the outline, decided by float (ours) or double
        // and vtkTriangle's own tolerance (VTK). The hit that one of them found is therefore on
        // an edge of its triangle.
        ++disagreements;
        double b0, b1, b2;
        if (vtk_hit) {
          const double* pc = picker->GetPCoords();
          b1 = pc[0];
          b2 = pc[1];
        } else {
          b1 = ours->b1;
          b2 = ours->b2;
        }
        b0 = 1 - b1 - b2;
        EXPECT_LT(std::min({b0, b1, b2}), 1e-3)
            << (vtk_hit ? "VTK" : "sketch") << " alone hits at " << x << "," << y
            << ", inside its triangle (barycentrics " << b0 << " " << b1 << " " << b2 << ")";
        continue;
      }
      if (!vtk_hit) continue;
      ++compared;
      const Vec3d ours_p = c.ray(x, y).at(ours->t);
      EXPECT_LT(length(ours_p - Vec3d{pp[0], pp[1], pp[2]}), 1e-4) << x << "," << y;
      if (picker->GetCellId() == static_cast<vtkIdType>(ours->triangle)) ++same_cell;
    }
  }
  EXPECT_GT(compared, 500);
  // The samples near the outline straddle it: about half hit.
  EXPECT_GT(near_hits, near_samples * 4 / 10);
  EXPECT_LT(near_hits, near_samples * 6 / 10);
  // Picks on an edge may name either neighbour; nearly all must name the same cell.
  EXPECT_GE(same_cell, compared * 99 / 100);
  // The band where the two may decide differently is as wide as float rounding of the ray
  // (about 1e-7 of the distance: 1e-4 pixel here) plus vtkTriangle's tolerance, against 6 pixels
  // of samples around the outline: fewer than 1 in 1000 of those can fall in it. 1% of them is
  // the bound; an engine that dropped hits at grazing incidence, or whose outline moved by a
  // tenth of a pixel, would disagree on many more.
  EXPECT_LE(disagreements, near_samples / 100)
      << disagreements << " hit/miss disagreements with vtkCellPicker, " << near_samples
      << " samples near the outline";
}

}  // namespace
}  // namespace sketch
