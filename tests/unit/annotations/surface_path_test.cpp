// SPDX-License-Identifier: BSD-3-Clause
#include "sketch/annotations/surface_path.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "../test_meshes.h"
#include "sketch/strokes/drawn_stroke.h"

namespace sketch {
namespace {

constexpr std::uint32_t kNo = MeshAdjacency::kNoTriangle;

/// The point (x, y) of testing::grid(n), bound to its triangle with exact barycentrics.
SurfaceHit grid_point(const Scene& scene, int surface, int n, double x, double y) {
  const int i = std::min(static_cast<int>(std::floor(x * n)), n - 1);
  const int j = std::min(static_cast<int>(std::floor(y * n)), n - 1);
  const double u = x * n - i, v = y * n - j;
  SurfaceHit h;
  h.surface = surface;
  h.triangle = 2 * (j * n + i) + (v > u ? 1 : 0);
  if (v > u) {  // upper: (i,j) (i+1,j+1) (i,j+1)
    h.b1 = u;
    h.b2 = v - u;
  } else {  // lower: (i,j) (i+1,j) (i+1,j+1)
    h.b1 = u - v;
    h.b2 = v;
  }
  SurfaceHit placed = *scene.reattach(h);
  placed.normal = {0, 0, 1};
  return placed;
}

double distance_to_segment(const Vec3d& p, const Vec3d& a, const Vec3d& b) {
  const Vec3d ab = b - a;
  const double t = std::clamp(dot(p - a, ab) / dot(ab, ab), 0.0, 1.0);
  return length(p - (a + ab * t));
}

/// The corner opposite which a point's barycentric is exactly 0 (-1: none), as an edge: edge e
/// runs from corner e to corner e + 1, opposite corner e + 2.
int edge_of(const SurfaceHit& h) {
  if (h.b2 == 0) return 0;
  if (1 - h.b1 - h.b2 == 0) return 1;
  if (h.b1 == 0) return 2;
  return -1;
}

/// Whether `p` lies in triangle `k` of the scene's mesh (world, within `tolerance`).
bool in_triangle(const Scene& scene, int surface, std::int64_t k, const Vec3d& p,
                 double tolerance) {
  SurfaceHit h;
  h.surface = surface;
  h.triangle = k;
  const Vec3d a = scene.reattach(h)->point;
  h.b1 = 1;
  const Vec3d b = scene.reattach(h)->point;
  h.b1 = 0;
  h.b2 = 1;
  const Vec3d c = scene.reattach(h)->point;
  // Barycentrics of p's projection onto the triangle's plane.
  const Vec3d e1 = b - a, e2 = c - a, q = p - a;
  const double d11 = dot(e1, e1), d12 = dot(e1, e2), d22 = dot(e2, e2);
  const double q1 = dot(q, e1), q2 = dot(q, e2), det = d11 * d22 - d12 * d12;
  const double u = (d22 * q1 - d12 * q2) / det, v = (d11 * q2 - d12 * q1) / det;
  const Vec3d on = a + e1 * u + e2 * v;
  return u >= -tolerance && v >= -tolerance && u + v <= 1 + tolerance &&
         length(p - on) <= tolerance;
}

/// Consecutive points of a walk share a triangle. Strictly: each crossing is bound to the
/// triangle it leaves, so the point after it is bound to the triangle across its edge (the
/// last point may be `to` after its copy bound there). Geometrically: every segment lies in
/// the triangle its end point is bound to.
::testing::AssertionResult consecutive_share_triangles(const Scene& scene,
                                                       const std::vector<SurfaceHit>& points) {
  const MeshAdjacency& adj = scene.adjacency(points.front().surface);
  for (std::size_t k = 0; k + 1 < points.size(); ++k) {
    const SurfaceHit& a = points[k];
    const SurfaceHit& b = points[k + 1];
    // The walk may leave its first point from a triangle across the edge (or around the
    // vertex) it lies within 1e-9 (barycentric) of.
    if (!in_triangle(scene, b.surface, b.triangle, a.point, k == 0 ? 1e-8 : 1e-9))
      return ::testing::AssertionFailure()
             << "point " << k << " is not in the triangle " << b.triangle << " of point " << k + 1;
    if (k == 0 || k + 2 == points.size() || a.triangle == b.triangle) continue;
    // A crossing on a vertex lies on two edges.
    const std::array<bool, 3> on{a.b2 == 0, 1 - a.b1 - a.b2 == 0, a.b1 == 0};
    bool across = false;
    for (int e = 0; e < 3; ++e)
      across = across || (on[e] && adj.neighbour(static_cast<std::size_t>(a.triangle), e) ==
                                       static_cast<std::uint32_t>(b.triangle));
    if (!across)
      return ::testing::AssertionFailure()
             << "crossing " << k << " (triangle " << a.triangle
             << ") is not followed by the triangle across, but by " << b.triangle;
  }
  return ::testing::AssertionSuccess();
}

double polyline_length(const std::vector<SurfaceHit>& points) {
  double total = 0;
  for (std::size_t k = 1; k < points.size(); ++k)
    total += length(points[k].point - points[k - 1].point);
  return total;
}

struct GridScene {
  explicit GridScene(int n_) : n(n_) {
    surface = scene.add_mesh(std::make_shared<TriangleMesh>(testing::grid(n)));
  }
  SurfaceHit at(double x, double y) const { return grid_point(scene, surface, n, x, y); }
  int n;
  Scene scene;
  int surface = 0;
};

/// How many grid lines (vertical, horizontal and diagonal x - y = k / n) the open segment
/// a-b crosses strictly inside, none at a vertex.
int lines_crossed(int n, const Vec3d& a, const Vec3d& b) {
  const auto between = [](double p, double q) {
    return static_cast<int>(std::abs(std::floor(q) - std::floor(p)));
  };
  return between(a.x * n, b.x * n) + between(a.y * n, b.y * n) +
         between((a.x - a.y) * n, (b.x - b.y) * n);
}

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

Camera camera_at(const Vec3d& position, const Vec3d& focal) {
  Camera c;
  c.position = position;
  c.focal_point = focal;
  c.viewport_width = 400;
  c.viewport_height = 300;
  return c;
}

Stroke stroke_of(const Camera& camera, const std::vector<std::array<double, 2>>& xy) {
  Stroke s;
  s.camera = camera;
  for (std::size_t i = 0; i < xy.size(); ++i)
    s.samples.push_back({xy[i][0], xy[i][1], 0.5 + 0.4 * std::sin(0.1 * i), 0, 0, 0.001 * i});
  return s;
}

std::vector<std::array<double, 2>> wave(int n, double x0, double x1, double y, double amp) {
  std::vector<std::array<double, 2>> xy;
  for (int i = 0; i < n; ++i) {
    const double t = static_cast<double>(i) / (n - 1);
    xy.push_back({x0 + (x1 - x0) * t, y + amp * std::sin(5 * t)});
  }
  return xy;
}

/// `to` of `turn` full turns, radius r pixels around (cx, cy), n samples.
std::vector<std::array<double, 2>> circle(int n, double turn, double cx, double cy, double r) {
  std::vector<std::array<double, 2>> xy;
  for (int i = 0; i < n; ++i) {
    const double a = 2 * std::numbers::pi * turn * i / n;
    xy.push_back({cx + r * std::cos(a), cy + r * std::sin(a)});
  }
  return xy;
}

/// trace_piece's path: starts and ends at the piece's hits, passes through every hit in order,
/// stays on the mesh, and between two hits lies on the plane through both and the eye (or the
/// view direction).
void check_traced(const Scene& scene, const ProjectedStroke& projection, const SurfacePath& path,
                  const Camera& camera) {
  ASSERT_EQ(projection.pieces.size(), 1u);
  const StrokePiece piece = projection.pieces[0];
  ASSERT_GT(piece.size(), 10u);
  EXPECT_TRUE(consecutive_share_triangles(scene, path.points));
  std::size_t next = piece.first;  // the sample hit expected next in the path
  std::vector<Vec3d> between;
  for (const SurfaceHit& p : path.points) {
    EXPECT_LT(length(p.point - scene.reattach(p)->point), 1e-12);  // on the mesh
    const SurfaceHit& sample = *projection.points[next];
    if (p.triangle != sample.triangle || !(p.point == sample.point)) {
      between.push_back(p.point);
      continue;
    }
    if (next > piece.first) {
      const Vec3d& a = projection.points[next - 1]->point;
      const Vec3d& b = sample.point;
      const Vec3d n =
          normalize(camera.parallel_projection ? cross(b - a, camera.frame().w)
                                               : cross(a - camera.position, b - camera.position));
      for (const Vec3d& q : between)
        EXPECT_LT(std::abs(dot(q - a, n)), 1e-9) << "between samples " << next - 1 << ", " << next;
    }
    between.clear();
    ++next;
  }
  EXPECT_EQ(next, piece.last + 1) << "not every sample is on the path";
  EXPECT_TRUE(between.empty());
}

TEST(SurfacePathTest, TracePieceOnSphere) {
  Scene scene;
  scene.add_mesh(std::make_shared<TriangleMesh>(testing::uv_sphere(32, 64)));
  for (const bool parallel : {false, true}) {
    Camera camera = camera_at({0.3, 0.2, 5}, {0, 0, 0});
    camera.parallel_projection = parallel;
    const Stroke stroke = stroke_of(camera, wave(60, 110, 290, 150, 40));
    const ProjectedStroke projection = project_stroke(scene, stroke);
    const SurfacePath path = trace_piece(scene, projection, projection.pieces.at(0), camera);
    EXPECT_GT(path.points.size(), 90u);  // crossings between the samples
    check_traced(scene, projection, path, camera);
    const DrawnStroke drawn = draw_stroke(scene, stroke);
    ASSERT_EQ(drawn.paths.size(), 1u);
    EXPECT_EQ(drawn.paths[0], path);
    EXPECT_FALSE(drawn.closed);
    EXPECT_NEAR(drawn.surface_length(), drawn.length(), 0.02 * drawn.length());
  }
}

TEST(SurfacePathTest, TracePieceOnTiltedGrid) {
  Scene scene;
  scene.add_mesh(std::make_shared<TriangleMesh>(testing::grid(16)));
  const Camera camera = camera_at({0.4, -0.6, 1.2}, {0.5, 0.5, 0});
  const Stroke stroke = stroke_of(camera, wave(50, 100, 300, 160, 50));
  const ProjectedStroke projection = project_stroke(scene, stroke);
  const SurfacePath path = trace_piece(scene, projection, projection.pieces.at(0), camera);
  check_traced(scene, projection, path, camera);
  for (const SurfaceHit& p : path.points)
    EXPECT_EQ(p.point.z, 0);
}

/// A grid split along x = 0.5 by duplicated vertices: no gap to see, but no shared edge.
TriangleMesh seamed_grid(int n) {
  TriangleMesh m = testing::grid(n);
  std::vector<std::uint32_t> twin(m.positions.size(), kNo);
  for (auto& t : m.triangles) {
    const float cx = (m.positions[t[0]].x + m.positions[t[1]].x + m.positions[t[2]].x) / 3;
    if (cx < 0.5f) continue;
    for (auto& v : t)
      if (m.positions[v].x == 0.5f) {
        if (twin[v] == kNo) {
          twin[v] = static_cast<std::uint32_t>(m.positions.size());
          m.positions.push_back(m.positions[v]);
        }
        v = twin[v];
      }
  }
  return m;
}

TEST(SurfacePathTest, TraceAcrossSeamFailsNamingSamples) {
  Scene scene;
  scene.add_mesh(std::make_shared<TriangleMesh>(seamed_grid(8)));
  const Camera camera = camera_at({0.5, 0.5, 2}, {0.5, 0.5, 0});
  const Stroke stroke = stroke_of(camera, wave(40, 120, 280, 150, 20));
  const ProjectedStroke projection = project_stroke(scene, stroke);
  ASSERT_EQ(projection.pieces.size(), 1u);
  try {
    (void)trace_piece(scene, projection, projection.pieces[0], camera);
    FAIL() << "crossed the seam";
  } catch (const PathError& e) {
    EXPECT_NE(std::string(e.what()).find("between samples 19 and 20"), std::string::npos)
        << e.what();
  }
  // draw_stroke keeps the stroke, with an empty path whose length is the hits' polyline.
  const DrawnStroke drawn = draw_stroke(scene, stroke);
  ASSERT_EQ(drawn.paths.size(), 1u);
  EXPECT_TRUE(drawn.paths[0].points.empty());
  double straight = 0;
  for (std::size_t i = 1; i < projection.points.size(); ++i)
    straight += length(projection.points[i]->point - projection.points[i - 1]->point);
  EXPECT_DOUBLE_EQ(drawn.surface_length(), straight);
}

struct SphereScene {
  SphereScene() { scene.add_mesh(std::make_shared<TriangleMesh>(testing::uv_sphere(32, 64))); }
  Scene scene;
  Camera camera = camera_at({0.2, 0.3, 5}, {0, 0, 0});
};

TEST(ClosingTest, EndsWithinClosePxClose) {
  const SphereScene s;
  // 100 samples round a circle: the last is 5 px from the first (close_px 6).
  const DrawnStroke drawn = draw_stroke(s.scene, stroke_of(s.camera, circle(100, 1, 200, 150, 80)));
  ASSERT_TRUE(drawn.closed);
  ASSERT_EQ(drawn.paths.size(), 1u);
  const SurfacePath& path = drawn.paths[0];
  EXPECT_TRUE(path.closed);
  ASSERT_EQ(drawn.curve.piece_segments.size(), 1u);
  EXPECT_EQ(drawn.curve.piece_segments[0], drawn.curve.segments.size());
  EXPECT_EQ(drawn.curve.segments.back().curve.p[3], drawn.curve.segments.front().curve.p[0]);
  EXPECT_EQ(drawn.curve.segments.back().pressure[3], drawn.curve.segments.front().pressure[0]);
  EXPECT_TRUE(consecutive_share_triangles(s.scene, path.points));
  // The closing walk: after the last sample's hit, on the plane through it and the first hit
  // holding their mean normal; the first point is not repeated.
  const SurfaceHit& last = *drawn.projection.points.back();
  const SurfaceHit& first = *drawn.projection.points.front();
  EXPECT_EQ(path.points.front(), [&] {
    SurfaceHit h = first;
    h.t = 0;
    return h;
  }());
  std::size_t k = path.points.size();
  while (k > 0 && !(path.points[k - 1].point == last.point))
    --k;
  ASSERT_GT(k, 0u);
  ASSERT_LT(k, path.points.size()) << "no closing crossings";
  const Vec3d n = normalize(cross(first.point - last.point, last.normal + first.normal));
  for (; k < path.points.size(); ++k)
    EXPECT_LT(std::abs(dot(path.points[k].point - last.point, n)), 1e-9);
  EXPECT_FALSE(path.points.back().point == first.point);
  EXPECT_NEAR(drawn.surface_length(), drawn.length(), 0.02 * drawn.length());
  EXPECT_GT(path.length(), (SurfacePath{path.points, false}.length()));
}

TEST(ClosingTest, EndsFartherApartStayOpen) {
  const SphereScene s;
  const auto open = [&](const Stroke& stroke) {
    const DrawnStroke drawn = draw_stroke(s.scene, stroke);
    EXPECT_EQ(drawn.paths.size(), 1u);
    EXPECT_FALSE(drawn.paths.empty() || drawn.paths[0].closed);
    EXPECT_NE(drawn.curve.segments.back().curve.p[3], drawn.curve.segments.front().curve.p[0]);
    return !drawn.closed;
  };
  // 7 px apart.
  EXPECT_TRUE(open(stroke_of(s.camera, circle(100, 0.986, 200, 150, 80))));
  // Three quarters of a circle.
  EXPECT_TRUE(open(stroke_of(s.camera, circle(100, 0.75, 200, 150, 80))));
  // A dash drawn there and back: the ends meet, but the pen went only 20 px (4 close_px: 24).
  std::vector<std::array<double, 2>> dash;
  for (int i = 0; i <= 20; ++i)
    dash.push_back({200.0 + (i <= 10 ? i : 20 - i), 150.0 + 0.1 * i});
  EXPECT_TRUE(open(stroke_of(s.camera, dash)));
  // Closing switched off.
  Stroke never = stroke_of(s.camera, circle(100, 1, 200, 150, 80));
  never.settings.close_px = 0;
  EXPECT_TRUE(open(never));
}

TEST(ClosingTest, ClosedStaysClosedWhenRefitReprojectedOrMoved) {
  SphereScene s;
  DrawnStroke drawn = draw_stroke(s.scene, stroke_of(s.camera, circle(80, 1, 200, 150, 60)));
  ASSERT_TRUE(drawn.closed);
  const DrawnStroke before = drawn;
  refit(drawn);
  EXPECT_EQ(drawn.curve, before.curve);
  reproject(drawn, s.scene);
  EXPECT_TRUE(drawn.closed);
  EXPECT_EQ(drawn.paths, before.paths);
  EXPECT_EQ(drawn.curve, before.curve);
  const Vec3d shift{0.5, -1, 2};
  s.scene.set_transform(0, AffineTransform::translation(shift));
  follow_surfaces(drawn, s.scene);
  EXPECT_TRUE(drawn.closed);
  ASSERT_EQ(drawn.paths[0].points.size(), before.paths[0].points.size());
  EXPECT_TRUE(drawn.paths[0].closed);
  for (std::size_t k = 0; k < drawn.paths[0].points.size(); ++k) {
    EXPECT_LT(length(drawn.paths[0].points[k].point - before.paths[0].points[k].point - shift),
              1e-12);
    EXPECT_GT(dot(drawn.paths[0].points[k].normal, before.paths[0].points[k].normal), 0.99);
  }
  EXPECT_LT(
      length(drawn.curve.segments.back().curve.p[3] - drawn.curve.segments.front().curve.p[0]),
      1e-12);
}

TEST(ClosingTest, ClosesOnAPlaneStraight) {
  Scene scene;
  scene.add_plane(DrawingPlane{});
  Stroke stroke = stroke_of(camera_at({0, 0, 5}, {0, 0, 0}), circle(60, 1, 200, 150, 50));
  stroke.settings.placement = Placement::plane;
  const DrawnStroke drawn = draw_stroke(scene, stroke);
  ASSERT_TRUE(drawn.closed);
  EXPECT_TRUE(drawn.paths[0].closed);
  EXPECT_EQ(drawn.paths[0].points.size(), 60u);  // the hits, joined straight
}

}  // namespace
}  // namespace sketch
