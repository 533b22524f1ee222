// SPDX-License-Identifier: BSD-3-Clause
// walk_between: across grids and spheres, through vertices, between snapped points, and its
// refusals.
#include "surface_path_test_support.h"

namespace sketch {
namespace {

using namespace path_testing;

TEST(SurfacePathTest, WalkAcrossFlatGridFollowsTheSegment) {
  const GridScene g(8);  // grid lines at multiples of 1/8: exact in float and double
  const SurfaceHit from = g.at(0.13, 0.21), to = g.at(0.87, 0.64);
  const Vec3d cut = cross(to.point - from.point, Vec3d{0, 0, 1});
  const auto path = walk_between(g.scene, from, to, from.point, cut);
  ASSERT_GE(path.size(), 2u);
  EXPECT_EQ(path.front(), from);
  EXPECT_EQ(path.back(), to);
  EXPECT_EQ(static_cast<int>(path.size()) - 2, lines_crossed(8, from.point, to.point));
  EXPECT_TRUE(consecutive_share_triangles(g.scene, path));
  double along = -1;
  for (std::size_t k = 1; k + 1 < path.size(); ++k) {
    const SurfaceHit& p = path[k];
    SCOPED_TRACE("crossing " + std::to_string(k));
    EXPECT_EQ(p.surface, g.surface);
    EXPECT_NE(edge_of(p), -1) << "not on an edge of its triangle";
    EXPECT_EQ(p.point.z, 0);
    EXPECT_LT(distance_to_segment(p.point, from.point, to.point), 1e-12);
    // On a grid line: x, y or x - y a multiple of 1/n.
    const double fx = p.point.x * 8, fy = p.point.y * 8, fd = (p.point.x - p.point.y) * 8;
    const double off = std::min({std::abs(fx - std::round(fx)), std::abs(fy - std::round(fy)),
                                 std::abs(fd - std::round(fd))});
    EXPECT_LT(off, 1e-12);
    EXPECT_EQ(p.point, g.scene.reattach(p)->point);
    EXPECT_GT(p.normal.z, 0.99);
    // In order along the segment.
    const double s = dot(p.point - from.point, to.point - from.point);
    EXPECT_GT(s, along);
    along = s;
  }
  const double straight = length(to.point - from.point);
  EXPECT_NEAR(polyline_length(path), straight, 1e-12 * straight);

  // Backwards: the same crossings in reverse order.
  const auto back = walk_between(g.scene, to, from, to.point, cut);
  ASSERT_EQ(back.size(), path.size());
  for (std::size_t k = 1; k + 1 < path.size(); ++k)
    EXPECT_LT(length(back[k].point - path[path.size() - 1 - k].point), 1e-12);
}

TEST(SurfacePathTest, SameTriangleIsJustBothPoints) {
  const GridScene g(4);
  const SurfaceHit from = g.at(0.30, 0.02), to = g.at(0.45, 0.10);
  ASSERT_EQ(from.triangle, to.triangle);
  const auto path = walk_between(g.scene, from, to, from.point, Vec3d{0, 1, 0});
  ASSERT_EQ(path.size(), 2u);
  EXPECT_EQ(path[0], from);
  EXPECT_EQ(path[1], to);
}

/// Walks a straight cut on the grid that passes exactly through grid vertices and checks
/// the walk stays on it.
void check_walk_through_vertices(const GridScene& g, double x0, double y0, double x1, double y1,
                                 const Vec3d& cut_point, const Vec3d& cut_normal) {
  const SurfaceHit from = g.at(x0, y0), to = g.at(x1, y1);
  const auto path = walk_between(g.scene, from, to, cut_point, cut_normal);
  ASSERT_GE(path.size(), 3u);
  EXPECT_EQ(path.front(), from);
  EXPECT_EQ(path.back(), to);
  EXPECT_TRUE(consecutive_share_triangles(g.scene, path));
  double along = -1;
  for (std::size_t k = 1; k + 1 < path.size(); ++k) {
    const Vec3d& p = path[k].point;
    EXPECT_NE(edge_of(path[k]), -1) << k;
    EXPECT_LT(distance_to_segment(p, from.point, to.point), 1e-12) << k;
    const double s = dot(p - from.point, to.point - from.point);
    EXPECT_GE(s, along) << k;  // a vertex may be recorded once per triangle around it
    along = s;
  }
  const double straight = length(to.point - from.point);
  EXPECT_NEAR(polyline_length(path), straight, 1e-12 * straight);
}

TEST(SurfacePathTest, WalkThroughGridVertex) {
  const GridScene g(8);  // vertices at multiples of 1/8: exact in float and double
  // Slope 0.6 through the vertex (0.5, 0.5) only.
  check_walk_through_vertices(g, 0.27, 0.362, 0.71, 0.626, {0.5, 0.5, 0}, {-3, 5, 0});
  // Slope 2 through the vertices (0.375, 0.25), (0.5, 0.5) and (0.625, 0.75).
  check_walk_through_vertices(g, 0.35, 0.2, 0.65, 0.8, {0.5, 0.5, 0}, {-2, 1, 0});
  check_walk_through_vertices(g, 0.65, 0.8, 0.35, 0.2, {0.5, 0.5, 0}, {2, -1, 0});
  // Along the horizontal grid line y = 0.5 and the diagonal x = y: along edges, through every
  // vertex, starting and ending on edges.
  check_walk_through_vertices(g, 0.13, 0.5, 0.77, 0.5, {0.5, 0.5, 0}, {0, 1, 0});
  check_walk_through_vertices(g, 0.77, 0.5, 0.13, 0.5, {0.5, 0.5, 0}, {0, -1, 0});
  check_walk_through_vertices(g, 0.13, 0.5, 0.77, 0.5, {0.5, 0.5, 0}, {0, -1, 0});
  check_walk_through_vertices(g, 0.13, 0.13, 0.77, 0.77, {0.5, 0.5, 0}, {-1, 1, 0});
  // From a vertex to a vertex.
  check_walk_through_vertices(g, 0.25, 0.125, 0.75, 0.625, {0.5, 0.375, 0}, {-1, 1, 0});
  check_walk_through_vertices(g, 0.25, 0.375, 0.625, 0.5, {0.25, 0.375, 0}, {-1, 3, 0});
  check_walk_through_vertices(g, 0.625, 0.5, 0.25, 0.375, {0.25, 0.375, 0}, {1, -3, 0});
}

TEST(SurfacePathTest, WalkOnSphereFollowsGreatCircle) {
  TriangleMesh sphere = testing::uv_sphere(24, 48);
  for (std::size_t k = 0; k < sphere.triangle_count(); k += 3)  // windings need not agree
    std::swap(sphere.triangles[k][1], sphere.triangles[k][2]);
  Scene scene;
  const int s = scene.add_mesh(std::make_shared<TriangleMesh>(sphere));
  const auto hit = [&](Vec3d dir) {
    dir = normalize(dir);
    return *scene.intersect(RayD{dir * 3.0, -dir});
  };
  const SurfaceHit from = hit({1, 0.2, 0.5}), to = hit({-0.3, 1, -0.6});
  const Vec3d n = normalize(cross(from.point, to.point));  // through the centre
  const auto path = walk_between(scene, from, to, Vec3d{0, 0, 0}, n);
  ASSERT_GT(path.size(), 10u);
  EXPECT_EQ(path.front(), from);
  EXPECT_EQ(path.back(), to);
  EXPECT_TRUE(consecutive_share_triangles(scene, path));
  for (std::size_t k = 1; k + 1 < path.size(); ++k) {
    const SurfaceHit& p = path[k];
    EXPECT_LT(std::abs(dot(p.point, n)), 1e-9) << k;
    EXPECT_NE(edge_of(p), -1) << k;
    EXPECT_EQ(p.point, scene.reattach(p)->point) << k;  // on the mesh
    EXPECT_LE(length(p.point), 1 + 1e-6);
    EXPECT_GT(length(p.point), std::cos(std::numbers::pi / 24) - 1e-6);
    EXPECT_GT(dot(p.normal, p.point), 0) << "normals keep facing out";
  }
  // The short way round, along the unit circle's arc (chords a little inside it).
  const double arc = std::acos(dot(normalize(from.point), normalize(to.point)));
  const double len = polyline_length(path);
  EXPECT_LT(len, arc * 1.001);
  EXPECT_GT(len, arc * 0.98);
}

/// Walks between points of the exact unit sphere snapped onto a UV sphere (on faces, edges
/// and vertices), on the plane through both holding their mean normal: every walk reaches its
/// end the short way, along the great circle's arc. Returns how many started on an edge or a
/// vertex.
int check_snapped_walks(int rings, int segments, unsigned seed, int pairs) {
  Scene scene;
  const int s = scene.add_mesh(std::make_shared<TriangleMesh>(testing::uv_sphere(rings, segments)));
  const TriangleMesh& m = scene.mesh(s);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(-1, 1), frac(0, 1);
  std::uniform_int_distribution<std::size_t> vertex(0, m.positions.size() - 1);
  std::uniform_int_distribution<std::size_t> tri(0, m.triangle_count() - 1);
  // A point of the unit sphere: random, over a mesh vertex, or over a point of an edge.
  const auto exact = [&](int kind) {
    Vec3d p;
    if (kind == 0) {
      do
        p = {unit(rng), unit(rng), unit(rng)};
      while (length(p) < 0.1 || length(p) > 1);
    } else if (kind == 1) {
      p = Vec3d(m.positions[vertex(rng)]);
    } else {
      const auto& t = m.triangles[tri(rng)];
      const int e = static_cast<int>(frac(rng) * 3) % 3;
      const double u = kind == 2 ? 0.5 : frac(rng);
      p = Vec3d(m.positions[t[e]]) * (1 - u) + Vec3d(m.positions[t[(e + 1) % 3]]) * u;
    }
    return normalize(p);
  };
  const auto on_boundary = [](const SurfaceHit& h) {
    return std::min({h.b1, h.b2, 1 - h.b1 - h.b2}) <= 1e-9;
  };
  const auto fmt = [](double x) {
    char text[32];
    std::snprintf(text, sizeof text, "%.3g", x);
    return std::string(text);
  };
  int boundary = 0;
  // A point over the meridian of segment `s` (vertex, edge midpoint or elsewhere on an edge).
  const auto meridian = [&](int seg, int kind) {
    const double theta =
        std::numbers::pi *
        (kind == 0 ? std::round(frac(rng) * rings)
                   : (std::floor(frac(rng) * rings) + (kind == 1 ? 0.5 : frac(rng)))) /
        rings;
    const double phi = 2 * std::numbers::pi * seg / segments;
    const Vec3d p{std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi),
                  std::cos(theta)};
    return p;
  };
  for (int k = 0; k < pairs; ++k) {
    Vec3d pa = exact(k % 4), pb = exact((k / 4) % 4);
    if (k % 5 == 4) {  // both on one meridian: the walk runs along its edges
      const int seg = static_cast<int>(frac(rng) * segments) % segments;
      pa = meridian(seg, k % 3);
      pb = meridian(seg, (k / 3) % 3);
    }
    const double arc = std::acos(std::clamp(dot(pa, pb), -1.0, 1.0));
    if (arc > 0.95 * std::numbers::pi || arc < 1e-6) continue;
    // Snapped normals face the query point: one on the mesh (a vertex) gets either side.
    const auto snapped = [&](const Vec3d& p) {
      SurfaceHit h = scene.snap(p)->hit;
      if (dot(h.normal, h.point) < 0) h.normal = -h.normal;
      return h;
    };
    const SurfaceHit a = snapped(pa), b = snapped(pb);
    boundary += on_boundary(a);
    const Vec3d n = cross(b.point - a.point, a.normal + b.normal);
    if (!(length(n) > 1e-9)) continue;
    SCOPED_TRACE("pair " + std::to_string(k) + ": triangles " + std::to_string(a.triangle) + " (" +
                 fmt(a.b1) + ", " + fmt(a.b2) + ") and " + std::to_string(b.triangle) + " (" +
                 fmt(b.b1) + ", " + fmt(b.b2) + ")");
    std::vector<SurfaceHit> path;
    try {
      path = walk_between(scene, a, b, a.point, n, 20000);
    } catch (const PathError& e) {
      ADD_FAILURE() << e.what();
      continue;
    }
    EXPECT_EQ(path.front(), a);
    EXPECT_EQ(path.back(), b);
    EXPECT_TRUE(consecutive_share_triangles(scene, path));
    // The short way along the circle where the plane meets the unit sphere (the plane is not
    // quite through the centre; chords are a little inside the sphere).
    const Vec3d centre = normalize(n) * dot(normalize(n), a.point);
    const double radius = std::sqrt(1 - dot(centre, centre));
    const double turn = std::acos(
        std::clamp(dot(normalize(a.point - centre), normalize(b.point - centre)), -1.0, 1.0));
    if (turn > 0.9 * std::numbers::pi) continue;
    const double len = polyline_length(path);
    EXPECT_LT(len, radius * turn * 1.03 + 0.01) << "the long way round?";
    EXPECT_GT(len, arc * 0.95 - 2.0 / rings);
  }
  return boundary;
}

TEST(SurfacePathTest, WalksBetweenSnappedPointsAreShort) {
  EXPECT_GT(check_snapped_walks(24, 48, 1, 1200), 100);
  EXPECT_GT(check_snapped_walks(60, 120, 2, 800), 100);
  EXPECT_GT(check_snapped_walks(7, 11, 3, 800), 100);
  EXPECT_GT(check_snapped_walks(5, 8, 4, 800), 100);
  EXPECT_GT(check_snapped_walks(100, 200, 5, 1500), 100);
}

TEST(SurfacePathTest, WalkAcrossHoleThrows) {
  TriangleMesh m = testing::grid(10);
  for (int j = 4; j < 6; ++j)  // a 2 x 2 hole in the middle; ids are kept
    for (int i = 4; i < 6; ++i)
      for (int t = 0; t < 2; ++t)
        m.triangles[static_cast<std::size_t>(2 * (j * 10 + i) + t)] = {0, 0, 0};
  GridScene g(10);
  g.scene = Scene();
  g.surface = g.scene.add_mesh(std::make_shared<TriangleMesh>(m));
  const SurfaceHit from = g.at(0.12, 0.47), to = g.at(0.91, 0.53);
  const Vec3d cut = cross(to.point - from.point, Vec3d{0, 0, 1});
  try {
    (void)walk_between(g.scene, from, to, from.point, cut);
    FAIL() << "walked across the hole";
  } catch (const PathError& e) {
    EXPECT_NE(std::string(e.what()).find("leaves the mesh"), std::string::npos) << e.what();
  }
  // Around it is fine.
  const SurfaceHit low = g.at(0.12, 0.17), high = g.at(0.91, 0.23);
  EXPECT_NO_THROW(
      (void)walk_between(g.scene, low, high, low.point, cross(high.point - low.point, {0, 0, 1})));
  // Off the border too.
  const SurfaceHit inside = g.at(0.5, 0.1);
  EXPECT_THROW((void)walk_between(g.scene, inside, g.at(0.9, 0.1), inside.point, {1, 1, 0}),
               PathError);
}

TEST(SurfacePathTest, WalkRefusesWhatItCannotWalk) {
  GridScene g(10);
  const int plane = g.scene.add_plane(DrawingPlane{});
  const int other = g.scene.add_mesh(std::make_shared<TriangleMesh>(testing::grid(10)));
  const SurfaceHit from = g.at(0.1, 0.1), to = g.at(0.9, 0.2);
  const Vec3d cut = cross(to.point - from.point, Vec3d{0, 0, 1});
  SurfaceHit on_plane = to;
  on_plane.surface = plane;
  on_plane.triangle = -1;
  EXPECT_THROW((void)walk_between(g.scene, from, on_plane, from.point, cut), PathError);
  SurfaceHit view = to;
  view.surface = kViewPlane;
  EXPECT_THROW((void)walk_between(g.scene, view, to, from.point, cut), PathError);
  const SurfaceHit elsewhere = grid_point(g.scene, other, 10, 0.9, 0.2);
  EXPECT_THROW((void)walk_between(g.scene, from, elsewhere, from.point, cut), PathError);
  EXPECT_THROW((void)walk_between(g.scene, from, to, from.point, cut, 3), PathError);
  EXPECT_NO_THROW((void)walk_between(g.scene, from, to, from.point, cut, 100));
  EXPECT_THROW((void)walk_between(g.scene, from, to, from.point, Vec3d{}), PathError);
}

}  // namespace
}  // namespace sketch
