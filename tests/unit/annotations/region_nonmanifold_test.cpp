// SPDX-License-Identifier: BSD-3-Clause
// cut_region on meshes that are not clean manifolds: a fin on an edge of a grid (an edge of
// three triangles), a doubled face (a triangle's copy with the other winding), the curves
// that cannot be cut there, and closed loops drawn on the bundled dragon scan.
#include <numbers>
#include <random>

#include "region_test_support.h"
#include "sketch/mesh/ply_file.h"
#include "sketch/strokes/drawn_stroke.h"

namespace sketch {
namespace {

using namespace region_testing;

constexpr int kN = 8;  // a power of two: the grid's float vertices are exact

std::uint32_t vertex_id(int i, int j) {
  return static_cast<std::uint32_t>(j * (kN + 1) + i);
}

/// grid(8) with a fin: a vertical triangle standing on the edge y = 1/2, 3/8 <= x <= 1/2
/// (shared by two grid triangles), so that edge has three. Returns the fin's triangle.
std::uint32_t add_fin(TriangleMesh& m) {
  m.positions.push_back({7.0f / 16, 0.5f, 0.25f});
  m.triangles.push_back(
      {vertex_id(3, 4), vertex_id(4, 4), static_cast<std::uint32_t>(m.positions.size() - 1)});
  return static_cast<std::uint32_t>(m.triangle_count() - 1);
}

/// The first triangle of grid cell (4, 4), and a copy of it with the other winding appended.
std::pair<std::uint32_t, std::uint32_t> add_copy(TriangleMesh& m) {
  const std::uint32_t k = 2 * (4 * kN + 4);
  const auto t = m.triangles[k];
  m.triangles.push_back({t[0], t[2], t[1]});
  return {k, static_cast<std::uint32_t>(m.triangle_count() - 1)};
}

bool has(const std::vector<std::uint32_t>& list, std::uint32_t t) {
  return std::binary_search(list.begin(), list.end(), t);
}

/// World area of the cut mesh's inside pieces, each piece's source counted as given.
double inside_area(const Region& r, const std::vector<std::uint32_t>& left_out = {}) {
  double a = 0;
  for (std::size_t i = 0; i < r.cut.triangles.size(); ++i) {
    if (!r.cut.inside[i]) continue;
    if (std::find(left_out.begin(), left_out.end(), r.cut.source_triangle[i]) != left_out.end())
      continue;
    const auto& t = r.cut.triangles[i];
    a += triangle_area(r.cut.points[t[0]], r.cut.points[t[1]], r.cut.points[t[2]]);
  }
  return a;
}

// Crosses the fin's edge once (its left side), at x = 0.433.
const std::vector<Vec2> kOverFin{{0.41, 0.31}, {0.71, 0.35}, {0.66, 0.69}, {0.45, 0.64}};
// Crosses the fin's edge twice, at x = 0.39 and 0.48.
const std::vector<Vec2> kNarrow{{0.39, 0.31}, {0.48, 0.29}, {0.48, 0.71}, {0.39, 0.68}};

TEST(RegionNonManifold, CurveAcrossAFinEdgeLeavesTheFinOut) {
  TriangleMesh m = testing::grid(kN);
  const std::uint32_t fin = add_fin(m);
  auto scene = scene_of(std::move(m));
  for (const auto* polygon : {&kOverFin, &kNarrow}) {
    const SurfacePath path = polygon_path(scene->mesh(0), kN, *polygon);
    SurfacePath reversed = path;  // its edge points bound to the triangle before, not after
    std::reverse(reversed.points.begin(), reversed.points.end());
    for (const SurfacePath* p : {&path, static_cast<const SurfacePath*>(&reversed)}) {
      const Region r = cut_region(*scene, *p);
      const double expected = polygon_area(*polygon);
      EXPECT_NEAR(r.area, expected, 1e-12);
      // The fin joins neither side: it is in neither area.
      EXPECT_NEAR(r.complement_area, 1 - expected, 1e-12);
      EXPECT_FALSE(has(r.inside_triangles, fin));
      EXPECT_FALSE(has(r.split_triangles, fin));
      EXPECT_NEAR(inside_area(r), r.area, 1e-12);
      const auto at = std::find(r.cut.source_triangle.begin(), r.cut.source_triangle.end(), fin);
      ASSERT_NE(at, r.cut.source_triangle.end());
      EXPECT_FALSE(r.cut.inside[static_cast<std::size_t>(at - r.cut.source_triangle.begin())]);
      const Region area = cut_region(*scene, *p, {}, RegionDetail::area_only);
      EXPECT_EQ(area.area, r.area);
    }
  }
}

TEST(RegionNonManifold, WalkedCurveAcrossAFinEdge) {
  // The same quadrilateral with its sides walked along the mesh (the walk crosses the fin's
  // edge into the grid triangle beyond, not up the fin).
  TriangleMesh m = testing::grid(kN);
  add_fin(m);
  auto scene = scene_of(std::move(m));
  const TriangleMesh& mesh = scene->mesh(0);
  SurfacePath path;
  path.closed = true;
  for (std::size_t i = 0; i < kOverFin.size(); ++i) {
    const Vec2 &a = kOverFin[i], &b = kOverFin[(i + 1) % kOverFin.size()];
    const SurfaceHit from = bind(mesh, a[0], a[1], a), to = bind(mesh, b[0], b[1], b);
    const Vec3d normal = cross(to.point - from.point, Vec3d{0, 0, 1});
    const auto steps = walk_between(*scene, from, to, from.point, normal);
    path.points.insert(path.points.end(), steps.begin(), steps.end() - 1);
  }
  const Region r = cut_region(*scene, path);
  EXPECT_NEAR(r.area, polygon_area(kOverFin), 1e-12);
  EXPECT_NEAR(r.complement_area, 1 - polygon_area(kOverFin), 1e-12);
}

TEST(RegionNonManifold, FinInsideTheCurveIsLeftOut) {
  // A fin on an edge the curve does not cross stays apart from the region (documented).
  TriangleMesh m = testing::grid(kN);
  const std::uint32_t fin = add_fin(m);
  auto scene = scene_of(std::move(m));
  const Region r = cut_region(*scene, polygon_path(scene->mesh(0), kN, kArrow));
  EXPECT_NEAR(r.area, polygon_area(kArrow), 1e-12);
  EXPECT_FALSE(has(r.inside_triangles, fin));
}

TEST(RegionNonManifold, DoubledFaceInsideCountsOnce) {
  TriangleMesh m = testing::grid(kN);
  const auto [face, copy] = add_copy(m);
  auto scene = scene_of(std::move(m));
  const Region r = cut_region(*scene, polygon_path(scene->mesh(0), kN, kArrow));
  EXPECT_NEAR(r.area, polygon_area(kArrow), 1e-12);
  EXPECT_NEAR(r.area + r.complement_area, 1.0, 1e-12);
  // Both copies are inside, and both are in the cut mesh, inside.
  EXPECT_TRUE(has(r.inside_triangles, face));
  EXPECT_TRUE(has(r.inside_triangles, copy));
  EXPECT_EQ(std::count(r.cut.source_triangle.begin(), r.cut.source_triangle.end(), copy), 1);
  EXPECT_NEAR(inside_area(r, {copy}), r.area, 1e-12);
  EXPECT_NEAR(inside_area(r), r.area + 1.0 / (2 * kN * kN), 1e-12);
}

TEST(RegionNonManifold, CurveThroughADoubledFace) {
  TriangleMesh m = testing::grid(kN);
  const auto [face, copy] = add_copy(m);
  auto scene = scene_of(std::move(m));
  const TriangleMesh& mesh = scene->mesh(0);
  // A triangle through cell (4, 4), with every other point in the doubled face bound to the
  // copy (barycentrics in the copy's corner order), as a walk may bind them.
  const std::vector<Vec2> polygon{{0.21, 0.23}, {0.57, 0.51}, {0.26, 0.69}};
  SurfacePath path = polygon_path(mesh, kN, polygon);
  int rebound = 0;
  for (SurfaceHit& p : path.points)
    if (p.triangle == face && rebound++ % 2 == 0) {
      const double w0 = 1 - p.b1 - p.b2;  // copy (t0, t2, t1): b1 is t2's weight
      p.triangle = copy;
      std::swap(p.b1, p.b2);
      EXPECT_NEAR(1 - p.b1 - p.b2, w0, 1e-15);
    }
  ASSERT_GE(rebound, 2);
  const Region r = cut_region(*scene, path);
  EXPECT_NEAR(r.area, polygon_area(polygon), 1e-12);
  EXPECT_NEAR(r.area + r.complement_area, 1.0, 1e-12);
  EXPECT_TRUE(has(r.split_triangles, face));
  EXPECT_TRUE(has(r.split_triangles, copy));
  EXPECT_NEAR(inside_area(r, {copy}), r.area, 1e-12);
  // The copy's pieces keep its winding (facing -z) and sum to it.
  double pieces = 0;
  for (std::size_t i = 0; i < r.cut.triangles.size(); ++i) {
    if (r.cut.source_triangle[i] != copy) continue;
    const auto& t = r.cut.triangles[i];
    const Vec3d n =
        cross(r.cut.points[t[1]] - r.cut.points[t[0]], r.cut.points[t[2]] - r.cut.points[t[0]]);
    EXPECT_LT(n.z, 0) << "piece " << i;
    pieces += 0.5 * length(n);
  }
  EXPECT_NEAR(pieces, 1.0 / (2 * kN * kN), 1e-12);
  // A seed given on the copy picks the same side as on the face.
  SurfaceHit seed;
  seed.surface = 0;
  seed.triangle = copy;
  seed.b1 = 0.05;  // at (0.55625, 0.50625), inside the triangle (read in the face's corner
  seed.b2 = 0.4;   // order it would be at (0.55625, 0.55), outside)
  const Region inside = cut_region(*scene, path, {seed}, RegionDetail::area_only);
  EXPECT_NEAR(inside.area, polygon_area(polygon), 1e-12);
  seed.b2 = 0.9;  // near the corner (5/8, 1/2): outside
  const Region outside = cut_region(*scene, path, {seed}, RegionDetail::area_only);
  EXPECT_NEAR(outside.area, 1 - polygon_area(polygon), 1e-12);
}

TEST(RegionNonManifold, CurvesThatCannotBeCutAtAFinSaySo) {
  TriangleMesh m = testing::grid(kN);
  const std::uint32_t fin = add_fin(m);
  auto scene = scene_of(std::move(m));
  const TriangleMesh& mesh = scene->mesh(0);
  // Along the fin's edge from x = 0.40 to 0.47.
  const std::vector<Vec2> along{{0.40, 0.5}, {0.47, 0.5}, {0.45, 0.62}};
  const std::string a = error_of(*scene, polygon_path(mesh, kN, along));
  EXPECT_NE(a.find("runs along an edge shared by 3 triangles"), std::string::npos) << a;
  // Over the fin: up it from the lower grid triangle and down into the upper one.
  const std::vector<Vec2> over{{0.40, 0.30}, {0.40, 0.5}, {0.47, 0.5}, {0.47, 0.70}};
  SurfacePath path = polygon_path(mesh, kN, over);
  const auto on_fin_edge = [&](const SurfaceHit& p, double x) {
    return std::abs(p.point.x - x) < 1e-12 && std::abs(p.point.y - 0.5) < 1e-12;
  };
  const auto q = std::find_if(path.points.begin(), path.points.end(),
                              [&](const SurfaceHit& p) { return on_fin_edge(p, 0.47); });
  ASSERT_NE(q, path.points.end());
  ASSERT_TRUE(on_fin_edge(*(q - 1), 0.40));
  SurfaceHit top;  // inside the fin
  top.surface = 0;
  top.triangle = fin;
  top.b1 = 0.3;
  top.b2 = 0.4;
  path.points.insert(q, *scene->reattach(top));
  const std::string c = error_of(*scene, path);
  EXPECT_NE(c.find("crosses an edge shared by 3 triangles"), std::string::npos) << c;
  EXPECT_NE(c.find("through 3 of those triangles"), std::string::npos) << c;
}

/// Uniform in [0, 1) from the generator's raw bits (the same on every standard library).
double unit(std::mt19937& rng) {
  return rng() / 4294967296.0;
}

TEST(RegionNonManifold, LoopsOnTheDragonScan) {
  // Closed loops drawn on the bundled scan (2,534 edges of three or more triangles, doubled
  // faces): before regions were cut across those, about 40% of them gave no region.
  auto mesh = std::make_shared<TriangleMesh>(read_ply_file(SKETCH_SAMPLE_DIR "/dragon.ply"));
  Scene scene;
  scene.add_mesh(mesh);
  const WorldBounds bounds = mesh->world_bounds();
  const Vec3d centre = (bounds.lower + bounds.upper) * 0.5;
  const double radius = 0.5 * length(bounds.upper - bounds.lower);
  // Each vertex set's lowest triangle: the copy a doubled face's area is counted on.
  std::vector<std::pair<std::array<std::uint32_t, 3>, std::uint32_t>> sets;
  for (std::uint32_t k = 0; k < mesh->triangle_count(); ++k) {
    auto t = mesh->triangles[k];
    std::sort(t.begin(), t.end());
    sets.push_back({t, k});
  }
  std::sort(sets.begin(), sets.end());
  std::vector<std::uint8_t> counted(mesh->triangle_count());
  for (std::size_t i = 0; i < sets.size(); ++i)
    counted[sets[i].second] = i == 0 || sets[i].first != sets[i - 1].first;
  std::mt19937 rng(11);
  int loops = 0, regions = 0;
  std::vector<std::string> errors;
  while (loops < 40) {
    const double z = 2 * unit(rng) - 1, phi = 2 * std::numbers::pi * unit(rng);
    const Vec3d dir{std::sqrt(1 - z * z) * std::cos(phi), std::sqrt(1 - z * z) * std::sin(phi), z};
    Stroke stroke;
    Camera& camera = stroke.camera;
    camera.focal_point = centre;
    camera.position = centre + dir * (radius * (1.6 + 2 * unit(rng)));
    camera.view_up = std::abs(dir.y) > 0.9 ? Vec3d{1, 0, 0} : Vec3d{0, 1, 0};
    camera.viewport_width = 800;
    camera.viewport_height = 600;
    camera.parallel_projection = unit(rng) < 0.2;
    camera.parallel_scale = radius * 1.1;
    const double cx = 200 + 400 * unit(rng), cy = 150 + 300 * unit(rng);
    const int n = 40 + static_cast<int>(81 * unit(rng));
    const double r = 15 + 45 * unit(rng), a0 = 2 * std::numbers::pi * unit(rng);
    for (int i = 0; i <= n; ++i) {  // the last sample on the first: the loop closes
      const double a = a0 + 2 * std::numbers::pi * i / n;
      stroke.samples.push_back({cx + r * std::cos(a), cy + r * std::sin(a), 1, 0, 0, 0.01 * i});
    }
    const ProjectedStroke projection = project_stroke(scene, stroke);
    if (projection.pieces.size() != 1 || projection.pieces[0].size() != stroke.samples.size())
      continue;  // off the dragon somewhere
    ++loops;
    const DrawnStroke drawn = draw_stroke(scene, stroke);
    if (!drawn.closed || drawn.paths.empty() || drawn.paths[0].points.empty()) continue;
    try {
      const Region region = cut_region(scene, drawn.paths[0]);
      ++regions;
      SCOPED_TRACE("loop " + std::to_string(loops));
      double inside = 0;
      for (std::size_t i = 0; i < region.cut.triangles.size(); ++i)
        if (region.cut.inside[i] && counted[region.cut.source_triangle[i]]) {
          const auto& t = region.cut.triangles[i];
          inside += triangle_area(region.cut.points[t[0]], region.cut.points[t[1]],
                                  region.cut.points[t[2]]);
        }
      EXPECT_NEAR(inside, region.area, 1e-9 * region.area);
      if (loops % 8 == 0)
        EXPECT_EQ(cut_region(scene, drawn.paths[0], {}, RegionDetail::area_only).area, region.area);
    } catch (const RegionError& e) {
      errors.push_back(e.what());
    }
  }
  std::printf("%d loops on the dragon, %d regions\n", loops, regions);
  EXPECT_GE(regions, 37);
  for (const std::string& e : errors)  // only curves through three faces of one edge
    EXPECT_NE(e.find("a non-manifold edge of the mesh"), std::string::npos) << e;
}

}  // namespace
}  // namespace sketch
