// SPDX-License-Identifier: BSD-3-Clause
// cut_region on a sphere's cap, the curves that bound no region, and the timing on a million
// triangles.
#include "region_test_support.h"

namespace sketch {
namespace {

using namespace region_testing;

TEST(RegionSphere, CircleOfLatitudeCutsTheCap) {
  // 200 rings x 256 segments: 101888 triangles.
  auto scene = scene_of(testing::uv_sphere(200, 256));
  ASSERT_GE(scene->mesh(0).triangle_count(), 100000u);
  const double h = 0.3037;
  const SurfacePath path =
      plane_section(scene->mesh(0), {0, 0, 1}, h, [](const Vec3d&) { return true; });
  ASSERT_GT(path.points.size(), 500u);
  const Region cap = cut_region(*scene, path);
  const double north = 2 * std::numbers::pi * (1 - h), south = 2 * std::numbers::pi * (1 + h);
  EXPECT_NEAR(cap.area, north, 0.005 * north);
  EXPECT_NEAR(cap.complement_area, south, 0.005 * south);
  EXPECT_NEAR(cap.perimeter, 2 * std::numbers::pi * std::sqrt(1 - h * h), 1e-3);
  expect_valid_cut(*scene, cap);
  // The larger side, by a seed at the south pole.
  RegionSide side;
  side.seed = SurfaceHit{};
  side.seed->surface = 0;
  side.seed->triangle = static_cast<std::int64_t>(scene->mesh(0).triangle_count() - 1);
  side.seed->b1 = side.seed->b2 = 1.0 / 3;
  const Region rest = cut_region(*scene, path, side, RegionDetail::area_only);
  EXPECT_NEAR(rest.area, south, 0.005 * south);
  EXPECT_NEAR(rest.area, cap.complement_area, 1e-12);
}

TEST(RegionErrors, OpenCurve) {
  auto scene = scene_of(testing::grid(32));
  SurfacePath path = polygon_path(scene->mesh(0), 32, kArrow);
  path.closed = false;
  EXPECT_EQ(error_of(*scene, path), "The curve is not closed: a region needs a closed curve.");
}

TEST(RegionErrors, CurveOnAPlane) {
  Scene scene;
  scene.add_plane(DrawingPlane{});
  SurfacePath path;
  path.closed = true;
  path.points.resize(4);
  for (auto& p : path.points)
    p.surface = 0;
  EXPECT_NE(error_of(scene, path).find("drawing plane"), std::string::npos);
}

TEST(RegionErrors, CurveAcrossAHole) {
  const int n = 32;
  TriangleMesh m = testing::grid(n);
  // Remove the triangle holding a point in the middle of the polygon's first edge.
  const Vec2 mid{(kArrow[0][0] + kArrow[1][0]) / 2, (kArrow[0][1] + kArrow[1][1]) / 2};
  std::size_t hole = 0;
  while (!contains(m, hole, mid[0], mid[1]))
    ++hole;
  m.triangles.erase(m.triangles.begin() + static_cast<std::ptrdiff_t>(hole));
  auto scene = scene_of(m);
  const SurfacePath path = polygon_path(scene->mesh(0), n, kArrow);
  const std::string error = error_of(*scene, path);
  EXPECT_NE(error.find("share no triangle: the curve is broken there"), std::string::npos) << error;
}

TEST(RegionErrors, TorusMeridianDoesNotSeparate) {
  const int nu = 64, nv = 24;
  auto scene = scene_of(torus(nu, nv, 1.0, 0.3));
  const double a = 2 * std::numbers::pi * 0.5 / nu + 0.01;  // between two rings of vertices
  const Vec3d dir{std::cos(a), std::sin(a), 0};
  const SurfacePath path = plane_section(scene->mesh(0), {-std::sin(a), std::cos(a), 0}, 0,
                                         [&](const Vec3d& c) { return dot(c, dir) > 0; });
  ASSERT_GT(path.points.size(), static_cast<std::size_t>(nv));
  EXPECT_EQ(error_of(*scene, path),
            "The curve does not separate the surface: it crosses itself or runs around a "
            "handle.");
  // A circle round the tube the other way (z = 0.1 cuts the torus in two circles, the outer
  // one alone) does not separate either; the pair of them would.
  const SurfacePath outer = plane_section(
      scene->mesh(0), {0, 0, 1}, 0.1, [](const Vec3d& c) { return std::hypot(c.x, c.y) > 1.0; });
  ASSERT_GT(outer.points.size(), static_cast<std::size_t>(nu));
  EXPECT_NE(error_of(*scene, outer).find("does not separate"), std::string::npos);
}

TEST(RegionErrors, SelfCrossingCurve) {
  const int n = 32;
  auto scene = scene_of(testing::grid(n));
  const std::vector<Vec2> bowtie{{0.2, 0.2}, {0.8, 0.7}, {0.8, 0.2}, {0.2, 0.7}};
  const std::string error = error_of(*scene, polygon_path(scene->mesh(0), n, bowtie));
  EXPECT_TRUE(error.find("crosses") != std::string::npos) << error;
}

TEST(RegionErrors, TooFewPoints) {
  auto scene = scene_of(testing::grid(4));
  SurfacePath path;
  path.closed = true;
  path.points = {bind(scene->mesh(0), 0.1, 0.05, {0.1, 0.05}),
                 bind(scene->mesh(0), 0.2, 0.04, {0.2, 0.04})};
  EXPECT_NE(error_of(*scene, path).find("fewer than three"), std::string::npos);
}

/// grid(n)'s layout over nx x ny cells of side 1 / nx (exact floats for nx a power of two).
TriangleMesh grid_rect(int nx, int ny) {
  TriangleMesh m;
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i)
      m.positions.push_back({static_cast<float>(i) / nx, static_cast<float>(j) / nx, 0.0f});
  const auto id = [&](int i, int j) { return static_cast<std::uint32_t>(j * (nx + 1) + i); };
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      m.triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      m.triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  return m;
}

// Timing on a 1M-triangle grid: run with --gtest_also_run_disabled_tests.
TEST(RegionTiming, DISABLED_ClosingCurveOnAMillionTriangles) {
  const int nx = 1024, ny = 512;  // 1048576 triangles
  auto scene = scene_of(grid_rect(nx, ny));
  const TriangleMesh& m = scene->mesh(0);
  std::vector<Vec2> circle;
  for (int k = 0; k < 40; ++k) {
    const double a = 2 * std::numbers::pi * (k + 0.37) / 40;
    circle.push_back({0.4312 + 0.02 * std::cos(a), 0.2127 + 0.02 * std::sin(a)});
  }
  // Points bound by their cell (the brute-force bind() is too slow here).
  const double h = 1.0 / nx;
  const auto cell_bind = [&](double x, double y, const Vec2& hint) {
    const int i = static_cast<int>(hint[0] / h), j = static_cast<int>(hint[1] / h);
    const bool lower = hint[0] - i * h > hint[1] - j * h;
    const std::size_t k = 2 * (static_cast<std::size_t>(j) * nx + i) + (lower ? 0 : 1);
    SurfaceHit hit;
    hit.surface = 0;
    hit.triangle = static_cast<std::int64_t>(k);
    Vec2 b = barycentrics(m, k, x, y);
    for (double& v : b)
      if (std::abs(v) < 1e-12) v = 0;
    hit.b1 = b[0];
    hit.b2 = b[1];
    return hit;
  };
  const SurfacePath path = polygon_path_by(cell_bind, nx, circle);
  const auto t0 = std::chrono::steady_clock::now();
  (void)scene->adjacency(0);  // built once per mesh, as in the app
  const double adjacency =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  const auto cpu_ms = [] {
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return ts.tv_sec * 1e3 + ts.tv_nsec * 1e-6;
  };
  // Median wall and thread CPU time of 9 runs (the machine may be shared).
  const auto time = [&](RegionDetail detail) {
    std::vector<double> wall, cpu;
    Region r;
    for (int k = 0; k < 9; ++k) {
      const auto t1 = std::chrono::steady_clock::now();
      const double c1 = cpu_ms();
      r = cut_region(*scene, path, {}, detail);
      cpu.push_back(cpu_ms() - c1);
      wall.push_back(
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t1).count());
    }
    std::sort(wall.begin(), wall.end());
    std::sort(cpu.begin(), cpu.end());
    EXPECT_NEAR(r.area, polygon_area(circle), 1e-9 * polygon_area(circle));
    return std::pair{wall[wall.size() / 2], cpu[cpu.size() / 2]};
  };
  const auto [area_wall, area_cpu] = time(RegionDetail::area_only);
  const auto [cut_wall, cut_cpu] = time(RegionDetail::cut_mesh);
  std::printf(
      "%zu triangles, %zu curve points: adjacency (once) %.1f ms; median of 9, wall (cpu): "
      "area only %.1f (%.1f) ms, with the cut mesh %.1f (%.1f) ms\n",
      m.triangle_count(), path.points.size(), adjacency, area_wall, area_cpu, cut_wall, cut_cpu);
}

}  // namespace
}  // namespace sketch
