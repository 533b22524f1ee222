// SPDX-License-Identifier: BSD-3-Clause
// project_onto_surface(): curves drawn on a plane above a sphere moved onto it, point by point,
// joined over the mesh, with their residuals; a point too far away is named.
#include "sketch/geodesics/surface_projection.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <numbers>

#include "../test_meshes.h"
#include "sketch/bvh/closest_point.h"

namespace sketch {
namespace {

// The plane z = 1.03, just above the unit sphere's top. (From much farther, the nearest points
// of a faceted sphere gather on its vertices and edges, and a projected curve zig-zags.)
constexpr double kHeight = 1.03;

/// Points on the plane z = kHeight above (x, y) = f(t), t in [0, 1]; n + 1 of them.
template <class F>
SurfacePath on_the_plane(int plane, int n, F f) {
  SurfacePath path;
  for (int i = 0; i <= n; ++i) {
    const auto [x, y] = f(static_cast<double>(i) / n);
    SurfaceHit h;
    h.surface = plane;
    h.point = {x, y, kHeight};
    h.normal = {0, 0, 1};
    path.points.push_back(h);
  }
  return path;
}

/// The same curve on the sphere itself (straight down, then onto the sphere), measured with
/// many points: what the projected curve's length should be.
template <class F>
double length_on_sphere(F f) {
  double total = 0;
  Vec3d last;
  for (int i = 0; i <= 4000; ++i) {
    const auto [x, y] = f(i / 4000.0);
    const Vec3d p{x, y, std::sqrt(1 - x * x - y * y)};
    if (i > 0) total += length(p - last);
    last = p;
  }
  return total;
}

struct Fixture {
  std::shared_ptr<const TriangleMesh> mesh =
      std::make_shared<const TriangleMesh>(testing::uv_sphere(64, 128));
  Scene scene;
  int plane = 0;
  Fixture() {
    scene.add_mesh(mesh);
    DrawingPlane p;
    p.point = {0, 0, kHeight};
    plane = scene.add_plane(p);
  }
  /// Each point lies on its triangle, and the point before it on the same triangle.
  void expect_bound(const SurfacePath& path) const {
    for (std::size_t i = 0; i < path.points.size(); ++i) {
      const SurfaceHit& h = path.points[i];
      ASSERT_EQ(h.surface, 0);
      const auto& t = mesh->triangles[static_cast<std::size_t>(h.triangle)];
      const Vec3d a(mesh->positions[t[0]]), b(mesh->positions[t[1]]), c(mesh->positions[t[2]]);
      EXPECT_LT(closest_on_triangle(h.point, a, b, c).distance2, 1e-20) << i;
      if (i > 0)
        EXPECT_LT(closest_on_triangle(path.points[i - 1].point, a, b, c).distance2, 1e-20)
            << "point " << i - 1 << " is off the triangle of point " << i;
    }
  }
};

TEST(ProjectOntoSurface, ACurveOnAPlaneAboveASphereLandsOnIt) {
  const Fixture f;
  const auto line = [](double t) { return std::pair{-0.2 + 0.4 * t, 0.05 + 0.1 * t * t}; };
  const SurfacePath drawn = on_the_plane(f.plane, 40, line);
  const ProjectedPath p = project_onto_surface(f.scene, drawn);
  EXPECT_EQ(p.surface, 0);
  ASSERT_EQ(p.residuals.size(), drawn.points.size());
  f.expect_bound(p.path);
  EXPECT_GE(p.path.points.size(), drawn.points.size());
  // Each point went to the sphere's nearest point: for a point above the sphere, straight at
  // its centre (residual |q| - 1, less the tessellation's shortfall of about 1e-3).
  for (std::size_t i = 0; i < drawn.points.size(); ++i) {
    const double expected = length(drawn.points[i].point) - 1;
    EXPECT_NEAR(p.residuals[i], expected, 2e-3) << i;
  }
  EXPECT_LE(p.median_residual, p.max_residual);
  EXPECT_NEAR(p.max_residual, *std::max_element(p.residuals.begin(), p.residuals.end()), 0);
  // Its length is the curve's over the sphere (seen from its centre), within 1%.
  const auto radial = [&](double t) {
    const auto [x, y] = line(t);
    const Vec3d q = normalize(Vec3d{x, y, kHeight});
    return std::pair{q.x, q.y};
  };
  const double expected = length_on_sphere(radial);
  EXPECT_NEAR(p.path.length(), expected, 0.01 * expected);
}

TEST(ProjectOntoSurface, AClosedCurveStaysClosed) {
  const Fixture f;
  const auto circle = [](double t) {
    const double a = 2 * std::numbers::pi * t * 0.98;
    return std::pair{0.15 * std::cos(a), 0.15 * std::sin(a)};
  };
  SurfacePath drawn = on_the_plane(f.plane, 60, circle);
  drawn.closed = true;
  const ProjectedPath p = project_onto_surface(f.scene, drawn);
  EXPECT_TRUE(p.path.closed);
  f.expect_bound(p.path);
  // The closing segment, last point to first, lies in the first point's triangle.
  SurfacePath around = p.path;
  around.points.push_back(p.path.points.front());
  around.closed = false;
  f.expect_bound(around);
}

TEST(ProjectOntoSurface, APointTooFarIsNamed) {
  const Fixture f;
  const SurfacePath drawn = on_the_plane(f.plane, 4, [](double t) {
    return std::pair{-0.2 + 0.4 * t, 0.0};
  });
  try {
    project_onto_surface(f.scene, drawn, 0.01);  // the plane is 0.03 above the sphere
    ADD_FAILURE() << "projected from too far";
  } catch (const PathError& e) {
    EXPECT_NE(std::string(e.what()).find("point 1 has no mesh within"), std::string::npos)
        << e.what();
  }
  EXPECT_THROW(project_onto_surface(f.scene, SurfacePath{}), PathError);
}

}  // namespace
}  // namespace sketch
