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

Camera camera_of(const Vec3d& position, const Vec3d& focal, double angle, int width, int height) {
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
      ADD_FAILURE() << "triangle " << k << ": its " << count[k] << " pieces sum to " << pieces[k]
                    << ", the triangle is " << whole << " (off by " << pieces[k] - whole << ")";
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
  EXPECT_NEAR(r.perimeter, drawn.paths[0].length(), 1e-8 * r.perimeter);
  expect_exact_cut(scene, r);
  const Region a = cut_region(scene, drawn.paths[0], {}, RegionDetail::area_only);
  EXPECT_EQ(a.area, r.area);
}

TEST(RegionPipeline, DocumentLoopOnTheSphereFileCutsExactly) {
  // tests/data/documents: the loop of `sketch3d-cli project` on sphere.off (2,208 triangles).
  Scene scene;
  scene.add_mesh(
      std::make_shared<const TriangleMesh>(read_off_file(kData + "/documents/sphere.off")));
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

/// (x, y) on testing::grid(n), bound to its cell's triangle (lower: b1 = u - v, b2 = v; upper:
/// b1 = u, b2 = v - u) with `lower` choosing which one when it is on the diagonal.
SurfaceHit grid_hit(const Scene& scene, int n, double x, double y, bool lower) {
  const int i = std::min(static_cast<int>(std::floor(x * n)), n - 1);
  const int j = std::min(static_cast<int>(std::floor(y * n)), n - 1);
  const double u = x * n - i, v = y * n - j;
  SurfaceHit h;
  h.surface = 0;
  h.triangle = 2 * (j * n + i) + (lower ? 0 : 1);
  h.b1 = lower ? u - v : u;
  h.b2 = lower ? v : v - u;
  SurfaceHit placed = *scene.reattach(h);
  placed.normal = {0, 0, 1};
  return placed;
}

/// The closed path through the points, each pair joined by walk_between on the vertical plane
/// through both (the last back to the first, as close_path does).
SurfacePath walked_loop(const Scene& scene, const std::vector<SurfaceHit>& corners) {
  SurfacePath path;
  path.points.push_back(corners[0]);
  for (std::size_t k = 0; k < corners.size(); ++k) {
    const SurfaceHit& a = corners[k];
    const SurfaceHit& b = corners[(k + 1) % corners.size()];
    const std::vector<SurfaceHit> steps =
        walk_between(scene, a, b, a.point, cross(b.point - a.point, Vec3d{0, 0, 1}));
    path.points.insert(path.points.end(), steps.begin() + 1,
                       k + 1 < corners.size() ? steps.end() : steps.end() - 1);
  }
  path.closed = true;
  return path;
}

TEST(RegionPipeline, WalkFromAPointWithinTheWalksEdgeToleranceOfAnEdge) {
  // A corner 5e-10 (barycentric) off the diagonal of its triangle: on the diagonal for the
  // walk, which leaves it from the triangle across; the cut must read it the same way.
  const int n = 8;
  Scene scene;
  scene.add_mesh(std::make_shared<const TriangleMesh>(testing::grid(n)));
  for (const double off : {5e-10, 1e-9, 3e-10, 0.0}) {
    SCOPED_TRACE(::testing::Message() << "off by " << off);
    SurfaceHit a = grid_hit(scene, n, 0.45, 0.45, true);  // on the diagonal of cell (3, 3)
    a.b1 = off;                                           // nudged into the lower triangle
    a = *scene.reattach(a);
    a.normal = {0, 0, 1};
    const SurfaceHit b = grid_hit(scene, n, 0.13, 0.81, false);
    const SurfaceHit c = grid_hit(scene, n, 0.07, 0.29, true);
    const SurfacePath path = walked_loop(scene, {a, b, c});
    Region r;
    ASSERT_NO_THROW(r = cut_region(scene, path));
    const double expected = 0.5 * std::abs(cross(b.point - a.point, c.point - a.point).z);
    EXPECT_NEAR(r.area, expected, 1e-9 * expected);
    expect_exact_cut(scene, r);
  }
}

/// A stroke of these display points (closing when its ends are within 40 px: the polygons
/// below are sampled sparsely).
Stroke stroke_through(const Camera& camera, const std::vector<std::array<double, 2>>& xy) {
  Stroke s;
  s.camera = camera;
  s.settings.close_px = 40;
  for (std::size_t i = 0; i < xy.size(); ++i)
    s.samples.push_back({xy[i][0], xy[i][1], 0.6, 0, 0, 0.005 * static_cast<double>(i)});
  return s;
}

double pen_area(const std::vector<std::array<double, 2>>& xy) {
  double a = 0;
  for (std::size_t i = 0; i < xy.size(); ++i) {
    const auto& u = xy[i];
    const auto& v = xy[(i + 1) % xy.size()];
    a += u[0] * v[1] - u[1] * v[0];
  }
  return std::abs(a) / 2;
}

/// Display points along the polygon (world corners), `per_edge` to an edge, the first corner
/// first and the last sample one step before it (the stroke's ends meet, closing it).
std::vector<std::array<double, 2>> pen_polygon(const Camera& camera,
                                               const std::vector<Vec3d>& corners, int per_edge) {
  std::vector<std::array<double, 2>> xy;
  for (std::size_t k = 0; k < corners.size(); ++k) {
    const Vec3d a = camera.to_display(corners[k]);
    const Vec3d b = camera.to_display(corners[(k + 1) % corners.size()]);
    for (int i = 0; i < per_edge; ++i) {
      const double t = static_cast<double>(i) / per_edge;
      xy.push_back({a.x + (b.x - a.x) * t, a.y + (b.y - a.y) * t});
    }
  }
  return xy;
}

struct GridUnderCamera {
  explicit GridUnderCamera(int n_) : n(n_) {
    scene.add_mesh(std::make_shared<const TriangleMesh>(testing::grid(n)));
  }
  int n;
  Scene scene;
  // Straight down at the grid's centre: display -> plane is a similarity.
  Camera camera = camera_of({0.5, 0.5, 2}, {0.5, 0.5, 0}, 30, 400, 300);
  double footprint() const { return camera.pixel_footprint(2); }
  Vec3d vertex(int i, int j) const {
    return {static_cast<double>(i) / n, static_cast<double>(j) / n, 0};
  }
  /// draw_stroke then cut_region: the area is the pen polygon's, on the plane.
  /// Returns how many of its path's points lie on mesh vertices.
  int expect_drawn_area(const std::vector<std::array<double, 2>>& xy) const {
    const DrawnStroke drawn = draw_stroke(scene, stroke_through(camera, xy));
    expect_drawn_area(stroke_through(camera, xy));
    int on_vertices = 0;
    for (const SurfaceHit& p : drawn.paths.at(0).points)
      on_vertices += (p.b1 <= 1e-9) + (p.b2 <= 1e-9) + (1 - p.b1 - p.b2 <= 1e-9) >= 2;
    return on_vertices;
  }
  void expect_drawn_area(const Stroke& stroke) const {
    std::vector<std::array<double, 2>> xy;
    for (const PenSample& p : stroke.samples)
      xy.push_back({p.x, p.y});
    const DrawnStroke drawn = draw_stroke(scene, stroke);
    ASSERT_TRUE(drawn.closed);
    ASSERT_EQ(drawn.paths.size(), 1u);
    ASSERT_FALSE(drawn.paths[0].points.empty());
    Region r;
    ASSERT_NO_THROW(r = cut_region(scene, drawn.paths[0]));
    // The hits' polygon (on z = 0): the region's area exactly. The pen polygon's area, scaled
    // by the pixel footprint squared: the same, up to the rounding of the hits (float rays).
    std::vector<std::array<double, 2>> hits;
    for (const auto& h : drawn.projection.points) {
      ASSERT_TRUE(h.has_value());
      hits.push_back({h->point.x, h->point.y});
    }
    const double expected = pen_area(hits);
    EXPECT_NEAR(r.area, expected, 1e-9 * expected);
    const double pen = pen_area(xy) * footprint() * footprint();
    EXPECT_NEAR(expected, pen, 1e-7 * pen);
    EXPECT_NEAR(r.perimeter, drawn.paths[0].length(), 1e-8 * r.perimeter);
    expect_exact_cut(scene, r);
    EXPECT_EQ(cut_region(scene, drawn.paths[0], {}, RegionDetail::area_only).area, r.area);
  }
};

TEST(RegionPipeline, DrawnLoopsOnAGridHaveThePenPolygonsArea) {
  const GridUnderCamera g(16);
  // Ellipses of the bench's kind, large and small, and one within a few cells.
  for (const auto& [cx, cy, r] : std::vector<std::array<double, 3>>{
           {200, 150, 80}, {190.3, 161.7, 23.1}, {231, 120, 9.5}, {200, 150, 110}}) {
    SCOPED_TRACE(::testing::Message() << "loop at " << cx << ", " << cy << " radius " << r);
    g.expect_drawn_area(ellipse_loop(g.camera, cx, cy, r, 120));
  }
}

TEST(RegionPipeline, DrawnLoopsThroughGridVerticesHaveThePenPolygonsArea) {
  const GridUnderCamera g(16);
  // Corners on grid vertices; the first edge runs along a grid line, the second along the
  // cells' diagonals, both through every vertex on them; samples every few pixels, so some
  // fall on vertices in between too.
  const std::vector<Vec3d> corners{g.vertex(4, 4),   g.vertex(10, 4), g.vertex(13, 7),
                                   g.vertex(13, 11), g.vertex(9, 13), g.vertex(5, 12),
                                   g.vertex(3, 8)};
  for (const int per_edge : {6, 12, 7}) {
    SCOPED_TRACE(::testing::Message() << per_edge << " samples an edge");
    EXPECT_GT(g.expect_drawn_area(pen_polygon(g.camera, corners, per_edge)), 20);
  }
  // A square along grid lines only: every sample on a grid line, the corners and every
  // second sample on vertices.
  EXPECT_GT(g.expect_drawn_area(pen_polygon(
                g.camera, {g.vertex(5, 5), g.vertex(9, 5), g.vertex(9, 9), g.vertex(5, 9)}, 8)),
            16);
  // A diamond along the cells' diagonals and a triangle with a corner on a vertex.
  g.expect_drawn_area(
      pen_polygon(g.camera, {g.vertex(8, 3), g.vertex(12, 7), g.vertex(8, 11), g.vertex(4, 7)}, 8));
  g.expect_drawn_area(
      pen_polygon(g.camera, {g.vertex(6, 6), Vec3d{0.71, 0.43, 0}, Vec3d{0.6, 0.77, 0}}, 9));
}

/// draw_stroke then cut_region on a closed mesh: the cut mesh is exact.
void expect_drawn_sphere_region(const Scene& scene, const Stroke& stroke, double min_area) {
  const DrawnStroke drawn = draw_stroke(scene, stroke);
  ASSERT_TRUE(drawn.closed);
  ASSERT_EQ(drawn.paths.size(), 1u);
  ASSERT_FALSE(drawn.paths[0].points.empty());
  Region r;
  ASSERT_NO_THROW(r = cut_region(scene, drawn.paths[0]));
  EXPECT_GT(r.area, min_area);
  EXPECT_LT(r.area, r.complement_area);
  EXPECT_NEAR(r.perimeter, drawn.paths[0].length(), 1e-8 * r.perimeter);
  expect_exact_cut(scene, r);
  EXPECT_EQ(cut_region(scene, drawn.paths[0], {}, RegionDetail::area_only).area, r.area);
}

TEST(RegionPipeline, DrawnLoopsOnSpheresCutExactly) {
  for (const auto& [rings, segments] :
       std::vector<std::array<int, 2>>{{24, 48}, {60, 120}, {7, 11}}) {
    Scene scene;
    scene.add_mesh(std::make_shared<const TriangleMesh>(testing::uv_sphere(rings, segments)));
    const Camera camera = camera_of({0.3, 0.2, 5}, {0, 0, 0}, 30, 800, 600);
    for (const auto& [cx, cy, r] :
         std::vector<std::array<double, 3>>{{400, 300, 120}, {371, 277, 35}, {452, 340, 60}}) {
      SCOPED_TRACE(::testing::Message() << rings << " x " << segments << " sphere, loop at " << cx
                                        << ", " << cy << " radius " << r);
      expect_drawn_sphere_region(scene, ellipse_loop(camera, cx, cy, r, 150), 1e-3);
    }
  }
}

TEST(RegionPipeline, DrawnLoopsThroughSphereVerticesCutExactly) {
  Scene scene;
  scene.add_mesh(std::make_shared<const TriangleMesh>(testing::uv_sphere(24, 48)));
  const TriangleMesh& m = scene.mesh(0);
  // Looking down at the north pole, slightly off: loops whose corners are mesh vertices (the
  // pole too), the samples between them on the screen's straight lines.
  const Camera camera = camera_of({0.2, -0.1, 5}, {0, 0, 0.9}, 30, 800, 600);
  const auto v = [&](int ring, int seg) {
    return Vec3d(m.positions[static_cast<std::size_t>(1 + (ring - 1) * 48 + seg % 48)]);
  };
  const std::vector<std::vector<Vec3d>> loops{
      {v(2, 0), v(2, 12), v(2, 24), v(2, 36)},
      {Vec3d(m.positions[0]), v(3, 5), v(4, 9), v(3, 14)},
      {v(1, 3), v(3, 7), v(5, 7), v(5, 3), v(3, 1)},
  };
  for (std::size_t k = 0; k < loops.size(); ++k)
    for (const int per_edge : {5, 11}) {
      SCOPED_TRACE(::testing::Message() << "loop " << k << ", " << per_edge << " samples an edge");
      expect_drawn_sphere_region(
          scene, stroke_through(camera, pen_polygon(camera, loops[k], per_edge)), 1e-4);
    }
}

}  // namespace
}  // namespace sketch
