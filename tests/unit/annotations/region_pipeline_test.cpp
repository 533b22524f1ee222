// SPDX-License-Identifier: BSD-3-Clause
// Regions of curves made by the real pipeline: draw_stroke (projection, trace_piece,
// close_path) then cut_region, on spheres and grids, through mesh vertices too.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <map>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include "../test_meshes.h"
#include "sketch/annotations/region.h"
#include "sketch/mesh/off_file.h"
#include "sketch/strokes/drawn_stroke.h"
#include "sketch/strokes/stroke_csv.h"

namespace sketch {
namespace {

const std::string kData = SKETCH_TEST_DATA;

double triangle_area(const Vec3d& a, const Vec3d& b, const Vec3d& c) {
  return 0.5 * length(cross(b - a, c - a));
}

double source_area(const Scene& scene, int surface, std::size_t k) {
  const TriangleMesh& m = scene.mesh(surface);
  const AffineTransform& place = scene.placement(surface);
  const auto& s = m.triangles[k];
  return triangle_area(place.apply_point(Vec3d(m.positions[s[0]])),
                       place.apply_point(Vec3d(m.positions[s[1]])),
                       place.apply_point(Vec3d(m.positions[s[2]])));
}

double mesh_area(const Scene& scene, int surface) {
  double area = 0;
  for (std::size_t k = 0; k < scene.mesh(surface).triangle_count(); ++k)
    area += source_area(scene, surface, k);
  return area;
}

Camera camera_of(const Vec3d& position, const Vec3d& focal, double angle, int width,
                 int height) {
  Camera c;
  c.position = position;
  c.focal_point = focal;
  c.view_up = {0, 1, 0};
  c.view_angle = angle;
  c.viewport_width = width;
  c.viewport_height = height;
  return c;
}

/// The bench's loop: n samples round (cx, cy), radii r and 0.8 r pixels, its ends 0.5% of a
/// turn apart.
Stroke ellipse_loop(const Camera& camera, double cx, double cy, double r, int n) {
  Stroke s;
  s.camera = camera;
  for (int i = 0; i < n; ++i) {
    const double a = 2 * std::numbers::pi * 0.995 * i / (n - 1);
    s.samples.push_back({cx + r * std::cos(a), cy + 0.8 * r * std::sin(a), 0.7, 0, 0, 0.005 * i});
  }
  return s;
}

/// The cut mesh is the mesh cut: each mesh triangle's pieces sum to it (to `tolerance`
/// relative), the inside pieces sum to the region, region and complement to the whole mesh.
void expect_exact_cut(const Scene& scene, const Region& region, double tolerance = 1e-12) {
  const CutMesh& cut = region.cut;
  const std::size_t nt = scene.mesh(region.surface).triangle_count();
  ASSERT_EQ(cut.triangles.size(), cut.source_triangle.size());
  ASSERT_EQ(cut.triangles.size(), cut.inside.size());
  std::vector<double> pieces(nt, 0);
  std::vector<int> count(nt, 0);
  double inside = 0, total = 0;
  for (std::size_t i = 0; i < cut.triangles.size(); ++i) {
    const auto& t = cut.triangles[i];
    const double a = triangle_area(cut.points[t[0]], cut.points[t[1]], cut.points[t[2]]);
    pieces[cut.source_triangle[i]] += a;
    ++count[cut.source_triangle[i]];
    if (cut.inside[i]) inside += a;
    total += a;
  }
  int wrong = 0;
  for (std::size_t k = 0; k < nt; ++k) {
    const double whole = source_area(scene, region.surface, k);
    if (std::abs(pieces[k] - whole) > tolerance * whole && ++wrong <= 5)
      ADD_FAILURE() << "triangle " << k << ": its " << count[k] << " pieces sum to "
                    << pieces[k] << ", the triangle is " << whole << " (off by "
                    << pieces[k] - whole << ")";
  }
  EXPECT_EQ(wrong, 0) << "triangles whose pieces do not sum to them";
  const double mesh = mesh_area(scene, region.surface);
  EXPECT_NEAR(total, mesh, tolerance * mesh);
  EXPECT_NEAR(inside, region.area, tolerance * mesh);
  EXPECT_NEAR(region.area + region.complement_area, mesh, tolerance * mesh);
}

TEST(RegionPipeline, DrawnLoopOnAFineUvSphereHasItsArea) {
  // The bench's loop (tests/bench/annotation_bench.cpp) on a smaller UV sphere.
  Scene scene;
  scene.add_mesh(std::make_shared<const TriangleMesh>(testing::uv_sphere(100, 200)));
  const Camera camera = camera_of({0.3, 0.2, 5}, {0, 0, 0}, 30, 800, 600);
  const DrawnStroke drawn = draw_stroke(scene, ellipse_loop(camera, 400, 300, 120, 200));
  ASSERT_TRUE(drawn.closed);
  ASSERT_EQ(drawn.paths.size(), 1u);
  ASSERT_FALSE(drawn.paths[0].points.empty());
  const Region r = cut_region(scene, drawn.paths[0]);
  EXPECT_GT(r.area, 0.1);
  EXPECT_LT(r.area, 0.6);
  EXPECT_NEAR(r.perimeter, drawn.paths[0].length(), 1e-12 * r.perimeter);
  expect_exact_cut(scene, r);
  const Region a = cut_region(scene, drawn.paths[0], {}, RegionDetail::area_only);
  EXPECT_EQ(a.area, r.area);
}

TEST(RegionPipeline, DocumentLoopOnTheSphereFileCutsExactly) {
  // tests/data/documents: the loop of `sketch3d-cli project` on sphere.off (2,208 triangles).
  Scene scene;
  scene.add_mesh(std::make_shared<const TriangleMesh>(read_off_file(kData + "/documents/sphere.off")));
  Stroke stroke;
  stroke.camera = camera_of({0, 0, 5}, {0, 0, 0}, 30, 400, 300);
  stroke.samples = read_stroke_csv_file(kData + "/documents/loop_stroke.csv");
  const DrawnStroke drawn = draw_stroke(scene, stroke);
  ASSERT_TRUE(drawn.closed);
  ASSERT_EQ(drawn.paths.size(), 1u);
  const Region r = cut_region(scene, drawn.paths[0]);
  EXPECT_GT(r.area, 0);
  expect_exact_cut(scene, r);
}

}  // namespace
}  // namespace sketch
