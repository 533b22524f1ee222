// SPDX-License-Identifier: BSD-3-Clause
#include "sketch/annotations/region.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <map>
#include <memory>
#include <numbers>
#include <set>
#include <string>
#include <vector>

#include "../test_meshes.h"

namespace sketch {
namespace {

using Vec2 = std::array<double, 2>;

std::shared_ptr<Scene> scene_of(TriangleMesh mesh,
                                const AffineTransform& transform = AffineTransform::identity()) {
  auto scene = std::make_shared<Scene>();
  scene->add_mesh(std::make_shared<const TriangleMesh>(std::move(mesh)), transform);
  return scene;
}

double triangle_area(const Vec3d& a, const Vec3d& b, const Vec3d& c) {
  return 0.5 * length(cross(b - a, c - a));
}

double mesh_area(const Scene& scene, int surface) {
  const TriangleMesh& m = scene.mesh(surface);
  const AffineTransform& place = scene.placement(surface);
  double area = 0;
  for (const auto& t : m.triangles)
    area += triangle_area(place.apply_point(Vec3d(m.positions[t[0]])),
                          place.apply_point(Vec3d(m.positions[t[1]])),
                          place.apply_point(Vec3d(m.positions[t[2]])));
  return area;
}

double polygon_area(const std::vector<Vec2>& p) {
  double a = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vec2 &u = p[i], &v = p[(i + 1) % p.size()];
    a += u[0] * v[1] - u[1] * v[0];
  }
  return std::abs(a) / 2;
}

// ---- Bound polylines of polygons on flat meshes (z = 0), independent of the path walk.

/// Barycentrics (b1, b2) of (x, y) in triangle k of a flat mesh.
Vec2 barycentrics(const TriangleMesh& m, std::size_t k, double x, double y) {
  const auto& t = m.triangles[k];
  const Vec3d a(m.positions[t[0]]), b(m.positions[t[1]]), c(m.positions[t[2]]);
  const double det = (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
  const double b1 = ((x - a.x) * (c.y - a.y) - (y - a.y) * (c.x - a.x)) / det;
  const double b2 = ((b.x - a.x) * (y - a.y) - (b.y - a.y) * (x - a.x)) / det;
  return {b1, b2};
}

bool contains(const TriangleMesh& m, std::size_t k, double x, double y) {
  const Vec2 b = barycentrics(m, k, x, y);
  return b[0] >= -1e-12 && b[1] >= -1e-12 && 1 - b[0] - b[1] >= -1e-12;
}

/// (x, y) bound to a triangle of the flat mesh that holds it and, when one does, `hint` too
/// (the midpoint of the piece the path takes next). Barycentrics within 1e-12 of 0 are 0.
SurfaceHit bind(const TriangleMesh& m, double x, double y, const Vec2& hint) {
  std::int64_t found = -1;
  for (std::size_t k = 0; k < m.triangle_count() && found < 0; ++k)
    if (contains(m, k, hint[0], hint[1]) && contains(m, k, x, y)) found = static_cast<int>(k);
  for (std::size_t k = 0; k < m.triangle_count() && found < 0; ++k)
    if (contains(m, k, x, y)) found = static_cast<int>(k);
  EXPECT_GE(found, 0) << "no triangle holds (" << x << ", " << y << ")";
  SurfaceHit h;
  h.surface = 0;
  h.triangle = found;
  Vec2 b = barycentrics(m, static_cast<std::size_t>(std::max<std::int64_t>(found, 0)), x, y);
  for (double& v : b)
    if (std::abs(v) < 1e-12) v = 0;
  if (std::abs(1 - b[0] - b[1]) < 1e-12) b[1] = 1 - b[0];
  h.b1 = b[0];
  h.b2 = b[1];
  h.point = {x, y, 0};
  return h;
}

/// The bound closed polyline of a polygon on grid(n) (or a grid with triangles removed): each
/// polygon edge cut where it crosses the grid lines x = i / n, y = j / n and the cells'
/// diagonals y - x = k / n, each point bound to the triangle of the piece that follows.
template <typename Bind>
SurfacePath polygon_path_by(const Bind& bind_point, int n, const std::vector<Vec2>& polygon) {
  SurfacePath path;
  path.closed = true;
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const Vec2 P = polygon[i], Q = polygon[(i + 1) % polygon.size()];
    const double dx = Q[0] - P[0], dy = Q[1] - P[1];
    std::vector<double> s{0.0};
    for (int k = -n; k <= 2 * n; ++k) {
      const double c = static_cast<double>(k) / n;
      if (dx != 0) s.push_back((c - P[0]) / dx);
      if (dy != 0) s.push_back((c - P[1]) / dy);
      if (dy - dx != 0) s.push_back((c - (P[1] - P[0])) / (dy - dx));
    }
    std::sort(s.begin(), s.end());
    std::vector<double> cuts;
    for (double v : s)
      if (v >= 0 && v < 1 - 1e-12 && (cuts.empty() || v - cuts.back() > 1e-12)) cuts.push_back(v);
    for (std::size_t k = 0; k < cuts.size(); ++k) {
      const double s0 = cuts[k], s1 = k + 1 < cuts.size() ? cuts[k + 1] : 1.0;
      const double sm = (s0 + s1) / 2;
      path.points.push_back(
          bind_point(P[0] + s0 * dx, P[1] + s0 * dy, Vec2{P[0] + sm * dx, P[1] + sm * dy}));
    }
  }
  return path;
}

SurfacePath polygon_path(const TriangleMesh& m, int n, const std::vector<Vec2>& polygon) {
  return polygon_path_by([&](double x, double y, const Vec2& hint) { return bind(m, x, y, hint); },
                         n, polygon);
}

// ---- Bound polylines of plane sections of closed meshes.

/// The loop where the plane dot(normal, p) = offset meets the mesh (no vertex on the plane),
/// from the first crossed triangle whose centroid passes `start`; each edge point bound,
/// alternately, to the triangle the loop leaves and to the one it enters.
template <typename Start>
SurfacePath plane_section(const TriangleMesh& m, const Vec3d& normal, double offset, Start start) {
  std::vector<double> d(m.positions.size());
  for (std::size_t i = 0; i < d.size(); ++i)
    d[i] = dot(normal, Vec3d(m.positions[i])) - offset;
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::vector<std::size_t>> edges;
  const auto key = [](std::uint32_t a, std::uint32_t b) {
    return std::pair{std::min(a, b), std::max(a, b)};
  };
  for (std::size_t k = 0; k < m.triangle_count(); ++k)
    for (int e = 0; e < 3; ++e)
      edges[key(m.triangles[k][e], m.triangles[k][(e + 1) % 3])].push_back(k);
  const auto crossed = [&](std::size_t k, int e) {
    return (d[m.triangles[k][e]] > 0) != (d[m.triangles[k][(e + 1) % 3]] > 0);
  };
  std::size_t first = m.triangle_count();
  for (std::size_t k = 0; k < m.triangle_count() && first == m.triangle_count(); ++k) {
    const auto& t = m.triangles[k];
    const Vec3d c =
        (Vec3d(m.positions[t[0]]) + Vec3d(m.positions[t[1]]) + Vec3d(m.positions[t[2]])) / 3.0;
    if ((crossed(k, 0) || crossed(k, 1)) && start(c)) first = k;
  }
  SurfacePath path;
  path.closed = true;
  if (first == m.triangle_count()) return path;
  std::size_t tri = first;
  int entered = crossed(first, 0) ? 0 : 1;
  for (int step = 0; step < 1000000; ++step) {
    int exit = 0;
    while (exit == entered || !crossed(tri, exit))
      ++exit;
    const auto& t = m.triangles[tri];
    const std::uint32_t u = t[exit], w = t[(exit + 1) % 3];
    const double s = d[u] / (d[u] - d[w]);  // from u to w
    const auto& across = edges[key(u, w)];
    const std::size_t next = across[0] == tri ? across[1] : across[0];
    const std::size_t bound = step % 2 == 0 ? tri : next;
    const auto& bt = m.triangles[bound];
    std::array<double, 3> wts{0, 0, 0};
    for (int c = 0; c < 3; ++c) {
      if (bt[c] == u) wts[c] = 1 - s;
      if (bt[c] == w) wts[c] = s;
    }
    SurfaceHit h;
    h.surface = 0;
    h.triangle = static_cast<std::int64_t>(bound);
    h.b1 = wts[1];
    h.b2 = wts[2];
    path.points.push_back(h);
    const auto& nt = m.triangles[next];
    for (int e = 0; e < 3; ++e)
      if (key(nt[e], nt[(e + 1) % 3]) == key(u, w)) entered = e;
    tri = next;
    if (tri == first) break;
  }
  return path;
}

/// A torus about the z axis: `nu` steps around the axis, `nv` around the tube.
TriangleMesh torus(int nu, int nv, double major, double minor) {
  TriangleMesh m;
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) {
      const double u = 2 * std::numbers::pi * i / nu, v = 2 * std::numbers::pi * j / nv;
      m.positions.push_back(
          Vec3f(Vec3d{(major + minor * std::cos(v)) * std::cos(u),
                      (major + minor * std::cos(v)) * std::sin(u), minor * std::sin(v)}));
    }
  const auto id = [&](int i, int j) {
    return static_cast<std::uint32_t>((i % nu) * nv + (j % nv));
  };
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) {
      m.triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      m.triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  return m;
}

// ---- Checks of a cut mesh.

/// Every piece nonzero, no duplicates, valid ids, each mesh triangle's pieces sum to it, the
/// inside pieces sum to the region, no T-junction (every edge has at most two pieces, and the
/// open edges are the mesh's own), and the edges between inside and outside pieces are the
/// curve (their length is the perimeter).
void expect_valid_cut(const Scene& scene, const Region& region) {
  const CutMesh& cut = region.cut;
  const TriangleMesh& m = scene.mesh(region.surface);
  const AffineTransform& place = scene.placement(region.surface);
  ASSERT_EQ(cut.triangles.size(), cut.inside.size());
  ASSERT_EQ(cut.triangles.size(), cut.source_triangle.size());
  ASSERT_GE(cut.points.size(), m.positions.size());
  std::vector<double> pieces(m.triangle_count(), 0);
  std::set<std::array<std::uint32_t, 3>> seen;
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::vector<std::size_t>> edges;
  double inside = 0;
  for (std::size_t i = 0; i < cut.triangles.size(); ++i) {
    auto t = cut.triangles[i];
    for (std::uint32_t v : t)
      ASSERT_LT(v, cut.points.size());
    ASSERT_LT(cut.source_triangle[i], m.triangle_count());
    const double a = triangle_area(cut.points[t[0]], cut.points[t[1]], cut.points[t[2]]);
    const auto& s = m.triangles[cut.source_triangle[i]];
    const double whole = triangle_area(place.apply_point(Vec3d(m.positions[s[0]])),
                                       place.apply_point(Vec3d(m.positions[s[1]])),
                                       place.apply_point(Vec3d(m.positions[s[2]])));
    EXPECT_GT(a, 1e-12 * whole) << "piece " << i << " of triangle " << cut.source_triangle[i];
    // Same winding as the source triangle.
    const Vec3d n = cross(cut.points[t[1]] - cut.points[t[0]], cut.points[t[2]] - cut.points[t[0]]);
    const Vec3d ns =
        cross(cut.points[s[1]] - cut.points[s[0]], cut.points[s[2]] - cut.points[s[0]]);
    EXPECT_GT(dot(n, ns), 0) << "piece " << i << " is flipped";
    pieces[cut.source_triangle[i]] += a;
    if (cut.inside[i]) inside += a;
    for (int e = 0; e < 3; ++e)
      edges[{std::min(t[e], t[(e + 1) % 3]), std::max(t[e], t[(e + 1) % 3])}].push_back(i);
    std::sort(t.begin(), t.end());
    EXPECT_TRUE(seen.insert(t).second) << "duplicate piece " << i;
  }
  for (std::size_t k = 0; k < m.triangle_count(); ++k) {
    const auto& s = m.triangles[k];
    const double whole = triangle_area(place.apply_point(Vec3d(m.positions[s[0]])),
                                       place.apply_point(Vec3d(m.positions[s[1]])),
                                       place.apply_point(Vec3d(m.positions[s[2]])));
    EXPECT_NEAR(pieces[k], whole, 1e-9 * whole) << "triangle " << k;
  }
  EXPECT_NEAR(inside, region.area, 1e-9 * region.area);
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> mesh_edges;
  for (const auto& s : m.triangles)
    for (int e = 0; e < 3; ++e)
      ++mesh_edges[{std::min(s[e], s[(e + 1) % 3]), std::max(s[e], s[(e + 1) % 3])}];
  std::size_t mesh_open = 0, cut_open = 0;
  for (const auto& [e, count] : mesh_edges)
    mesh_open += count == 1;
  double between = 0;
  for (const auto& [e, users] : edges) {
    EXPECT_LE(users.size(), 2u) << "edge " << e.first << "-" << e.second;
    cut_open += users.size() == 1;
    if (users.size() == 2 && cut.inside[users[0]] != cut.inside[users[1]])
      between += length(cut.points[e.second] - cut.points[e.first]);
  }
  EXPECT_EQ(cut_open, mesh_open) << "a T-junction, or a piece missing";
  EXPECT_NEAR(between, region.perimeter, 1e-9 * region.perimeter);
}

std::string error_of(const Scene& scene, const SurfacePath& path, const RegionSide& side = {}) {
  try {
    cut_region(scene, path, side);
  } catch (const RegionError& e) {
    return e.what();
  }
  return "no error";
}

// A generic non-convex polygon, its vertices off the grid lines.
const std::vector<Vec2> kArrow{{0.213, 0.171}, {0.781, 0.237}, {0.693, 0.512}, {0.871, 0.833},
                               {0.452, 0.611}, {0.137, 0.874}, {0.338, 0.447}};

TEST(RegionGrid, NonConvexPolygonHasItsArea) {
  const int n = 32;  // a power of two: the grid's float vertices are exact
  auto scene = scene_of(testing::grid(n));
  const SurfacePath path = polygon_path(scene->mesh(0), n, kArrow);
  ASSERT_GT(path.points.size(), 100u);
  const Region r = cut_region(*scene, path);
  const double expected = polygon_area(kArrow);
  EXPECT_NEAR(r.area, expected, 1e-9 * expected);
  EXPECT_NEAR(r.area + r.complement_area, 1.0, 1e-12);
  double perimeter = 0;
  for (std::size_t i = 0; i < kArrow.size(); ++i) {
    const Vec2 &a = kArrow[i], &b = kArrow[(i + 1) % kArrow.size()];
    perimeter += std::hypot(b[0] - a[0], b[1] - a[1]);
  }
  EXPECT_NEAR(r.perimeter, perimeter, 1e-12);
  EXPECT_FALSE(r.split_triangles.empty());
  EXPECT_FALSE(r.inside_triangles.empty());
  EXPECT_TRUE(std::is_sorted(r.inside_triangles.begin(), r.inside_triangles.end()));
  expect_valid_cut(*scene, r);
  // The same curve walked the other way round, and without the cut mesh.
  SurfacePath reversed = path;
  std::reverse(reversed.points.begin(), reversed.points.end());
  const Region back = cut_region(*scene, reversed, {}, RegionDetail::area_only);
  EXPECT_NEAR(back.area, r.area, 1e-14);
  EXPECT_TRUE(back.cut.triangles.empty());
  EXPECT_EQ(back.inside_triangles, r.inside_triangles);
  EXPECT_EQ(back.split_triangles, r.split_triangles);
}

TEST(RegionGrid, EdgePointsWithinTheContractsTolerance) {
  // Points on edges whose zero barycentric is off by up to 1e-12, as a walk may leave them.
  const int n = 32;
  auto scene = scene_of(testing::grid(n));
  SurfacePath path = polygon_path(scene->mesh(0), n, kArrow);
  int k = 0;
  for (SurfaceHit& p : path.points) {
    const double noise = (++k % 2 ? 1 : -1) * 7e-13;
    if (p.b1 == 0) p.b1 = noise;
    if (p.b2 == 0) p.b2 = noise;
    if (p.b1 + p.b2 == 1) p.b1 -= noise;
  }
  const Region r = cut_region(*scene, path);
  EXPECT_NEAR(r.area, polygon_area(kArrow), 1e-9 * polygon_area(kArrow));
  expect_valid_cut(*scene, r);
}

TEST(RegionGrid, ZigzagAcrossOneEdge) {
  // A comb crossing the vertical edge x = 1/2 (edge 1 of the lower-right triangle of cell
  // (0, 0): rounded coordinates) eight times: its pieces have runs of points on that edge.
  auto scene = scene_of(testing::grid(2));
  std::vector<Vec2> comb{{0.45, 0.02}, {0.47, 0.02}};
  for (int k = 0; k < 4; ++k) {
    const double y = 0.05 + 0.1 * k;
    comb.push_back({0.47, y});
    comb.push_back({0.57, y});
    comb.push_back({0.57, y + 0.05});
    comb.push_back({0.47, y + 0.05});
  }
  comb.push_back({0.45, 0.45});
  const SurfacePath path = polygon_path(scene->mesh(0), 2, comb);
  const Region r = cut_region(*scene, path);
  EXPECT_NEAR(r.area, polygon_area(comb), 1e-14);
  EXPECT_NEAR(r.area + r.complement_area, 1.0, 1e-14);
  expect_valid_cut(*scene, r);
}

TEST(RegionGrid, PolygonThroughGridVerticesAndAlongEdges) {
  const int n = 32;
  auto scene = scene_of(testing::grid(n));
  const double h = 1.0 / n;
  // Along the grid lines y = 4h and x = 20h, down a cell diagonal, then a slope-2 edge through
  // the vertices (6h, 8h), (8h, 12h), ..., an apex touching the line y = 26h at one point,
  // and a free edge back.
  const std::vector<Vec2> polygon{{4 * h, 4 * h},      {20 * h, 4 * h},  {20 * h, 14 * h},
                                  {16 * h, 10 * h},    {14 * h, 20 * h}, {11.3 * h, 26 * h},
                                  {8.7 * h, 21.1 * h}, {4 * h, 12 * h}};
  const SurfacePath path = polygon_path(scene->mesh(0), n, polygon);
  const Region r = cut_region(*scene, path);
  const double expected = polygon_area(polygon);
  EXPECT_NEAR(r.area, expected, 1e-9 * expected);
  EXPECT_NEAR(r.area + r.complement_area, 1.0, 1e-12);
  expect_valid_cut(*scene, r);
}

TEST(RegionGrid, SquareAlongGridLinesKeepsWholeTriangles) {
  const int n = 16;
  auto scene = scene_of(testing::grid(n));
  const double h = 1.0 / n;
  const std::vector<Vec2> square{{3 * h, 3 * h}, {9 * h, 3 * h}, {9 * h, 7 * h}, {3 * h, 7 * h}};
  const Region r = cut_region(*scene, polygon_path(scene->mesh(0), n, square));
  EXPECT_NEAR(r.area, 24 * h * h, 1e-14);
  EXPECT_EQ(r.inside_triangles.size(), 48u);
  EXPECT_TRUE(r.split_triangles.empty());
  EXPECT_EQ(r.cut.triangles.size(), scene->mesh(0).triangle_count());
  expect_valid_cut(*scene, r);
}

TEST(RegionGrid, CurveInsideOneTriangle) {
  // A coarse grid: the whole curve lies inside one triangle, whose rest has a hole.
  auto scene = scene_of(testing::grid(2));
  const std::vector<Vec2> small{{0.30, 0.05}, {0.45, 0.12}, {0.40, 0.20}, {0.34, 0.11}};
  const SurfacePath path = polygon_path(scene->mesh(0), 2, small);
  ASSERT_EQ(path.points.size(), small.size());
  const Region r = cut_region(*scene, path);
  EXPECT_NEAR(r.area, polygon_area(small), 1e-15);
  EXPECT_NEAR(r.area + r.complement_area, 1.0, 1e-14);
  EXPECT_EQ(r.split_triangles.size(), 1u);
  expect_valid_cut(*scene, r);
  // The larger side by a seed outside the curve but in the same triangle.
  RegionSide side;
  side.seed = bind(scene->mesh(0), 0.42, 0.05, {0.42, 0.05});
  const Region big = cut_region(*scene, path, side);
  EXPECT_NEAR(big.area, 1.0 - polygon_area(small), 1e-14);
  expect_valid_cut(*scene, big);
}

TEST(RegionGrid, MovedMeshMeasuresInWorldUnits) {
  const int n = 32;
  const AffineTransform place = AffineTransform::translation({1000, -20, 7}) *
                                AffineTransform::rotation({1, 2, 3}, 40) *
                                AffineTransform::scaling(2.5);
  auto scene = scene_of(testing::grid(n), place);
  const Region r = cut_region(*scene, polygon_path(scene->mesh(0), n, kArrow));
  const double expected = polygon_area(kArrow) * 2.5 * 2.5;
  EXPECT_NEAR(r.area, expected, 1e-9 * expected);
  EXPECT_NEAR(r.area + r.complement_area, mesh_area(*scene, 0), 1e-12 * 6.25);
  expect_valid_cut(*scene, r);
}

TEST(RegionSeed, SeedPicksItsSide) {
  const int n = 32;
  auto scene = scene_of(testing::grid(n));
  const SurfacePath path = polygon_path(scene->mesh(0), n, kArrow);
  const double polygon = polygon_area(kArrow);
  ASSERT_LT(polygon, 0.5);  // unseeded, the polygon is the smaller side
  RegionSide outside;
  outside.seed = bind(scene->mesh(0), 0.95, 0.05, {0.95, 0.05});
  const Region out = cut_region(*scene, path, outside);
  EXPECT_NEAR(out.area, 1 - polygon, 1e-9);
  EXPECT_NEAR(out.complement_area, polygon, 1e-9);
  expect_valid_cut(*scene, out);
  RegionSide in;
  in.seed = bind(scene->mesh(0), 0.5, 0.4, {0.5, 0.4});
  EXPECT_NEAR(cut_region(*scene, path, in).area, polygon, 1e-9);
  // A seed in a triangle the curve splits, on each side of it.
  RegionSide near_in, near_out;
  near_in.seed = bind(scene->mesh(0), 0.213 + 0.002, 0.171 + 0.0015, {0.215, 0.1725});
  near_out.seed = bind(scene->mesh(0), 0.213 - 0.002, 0.171, {0.211, 0.171});
  EXPECT_NEAR(cut_region(*scene, path, near_in).area, polygon, 1e-9);
  EXPECT_NEAR(cut_region(*scene, path, near_out).area, 1 - polygon, 1e-9);
  // A seed on another mesh.
  RegionSide elsewhere;
  elsewhere.seed = outside.seed;
  elsewhere.seed->surface = 3;
  EXPECT_NE(error_of(*scene, path, elsewhere).find("seed"), std::string::npos);
}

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
