// SPDX-License-Identifier: BSD-3-Clause
// Where walks may go: across edges of four triangles, within the wedge swept by two sample rays
// (not round a hole, nor the long way round), round a small fold of the surface, and between a
// triangle and its copy.
#include <map>
#include <tuple>

#include "surface_path_test_support.h"

namespace sketch {
namespace {

using namespace path_testing;

/// Axis-aligned boxes of whole units, each face an n x n grid, with vertices merged by
/// position: boxes that touch along an edge share its vertices, so that edge is shared by four
/// triangles.
TriangleMesh boxes(const std::vector<std::array<int, 6>>& extents, int n) {
  TriangleMesh m;
  std::map<std::tuple<int, int, int>, std::uint32_t> index;
  const auto vertex = [&](int x, int y, int z) {  // in 1/n units
    const auto [it, fresh] =
        index.try_emplace({x, y, z}, static_cast<std::uint32_t>(m.positions.size()));
    if (fresh)
      m.positions.push_back({static_cast<float>(x) / static_cast<float>(n),
                             static_cast<float>(y) / static_cast<float>(n),
                             static_cast<float>(z) / static_cast<float>(n)});
    return it->second;
  };
  for (const auto& e : extents) {
    const std::array<int, 3> lo{e[0] * n, e[1] * n, e[2] * n}, hi{e[3] * n, e[4] * n, e[5] * n};
    for (int axis = 0; axis < 3; ++axis)
      for (int side = 0; side < 2; ++side) {
        const int u = (axis + 1) % 3, v = (axis + 2) % 3;
        const int du = (hi[u] - lo[u]) / n, dv = (hi[v] - lo[v]) / n;
        for (int j = 0; j < n; ++j)
          for (int i = 0; i < n; ++i) {
            std::array<std::uint32_t, 4> q{};
            for (int c = 0; c < 4; ++c) {
              std::array<int, 3> p{};
              p[axis] = side ? hi[axis] : lo[axis];
              p[u] = lo[u] + du * (i + (c == 1 || c == 2));
              p[v] = lo[v] + dv * (j + (c >= 2));
              q[c] = vertex(p[0], p[1], p[2]);
            }
            m.triangles.push_back({q[0], q[1], q[2]});
            m.triangles.push_back({q[0], q[2], q[3]});
          }
      }
  }
  return m;
}

Camera looking(const Vec3d& position, const Vec3d& focal, bool parallel = false) {
  Camera c;
  c.position = position;
  c.focal_point = focal;
  c.view_up = std::abs(normalize(focal - position).z) > 0.9 ? Vec3d{0, 1, 0} : Vec3d{0, 0, 1};
  c.viewport_width = 400;
  c.viewport_height = 300;
  c.parallel_projection = parallel;
  c.parallel_scale = 2;
  return c;
}

/// Where the ray from `origin` towards `target` first meets the scene.
SurfaceHit hit_towards(const Scene& scene, const Vec3d& origin, const Vec3d& target) {
  const std::optional<SurfaceHit> h = scene.intersect(RayD{origin, normalize(target - origin)});
  EXPECT_TRUE(h.has_value());
  SurfaceHit hit = h.value_or(SurfaceHit{});
  hit.t = 0;
  return hit;
}

double max_distance_to_plane(const std::vector<SurfaceHit>& path, const Vec3d& p, const Vec3d& n) {
  double worst = 0;
  for (const SurfaceHit& h : path)
    worst = std::max(worst, std::abs(dot(h.point - p, normalize(n))));
  return worst;
}

// The plane z = 0.5 meets two unit boxes touching along the edge x = y = 1 in two square
// loops that touch there. From a face of one box to a face of the other, the walk goes through
// that edge (shared by four triangles) the near way: 0.3 along each face.
TEST(SurfacePathSweepTest, WalkCrossesAnEdgeOfFourTriangles) {
  Scene scene;
  scene.add_mesh(
      std::make_shared<TriangleMesh>(boxes({{0, 0, 0, 1, 1, 1}, {1, 1, 0, 2, 2, 1}}, 5)));
  const SurfaceHit a = hit_towards(scene, {3, 0.7, 0.5}, {1, 0.7, 0.5});   // box A, x = 1
  const SurfaceHit b = hit_towards(scene, {1.3, -2, 0.5}, {1.3, 1, 0.5});  // box B, y = 1
  ASSERT_NEAR(a.point.x, 1, 1e-12);
  ASSERT_NEAR(b.point.y, 1, 1e-12);
  for (const bool backwards : {false, true}) {
    SCOPED_TRACE(backwards ? "backwards" : "forwards");
    const SurfaceHit& from = backwards ? b : a;
    const SurfaceHit& to = backwards ? a : b;
    std::vector<SurfaceHit> path;
    ASSERT_NO_THROW(path = walk_between(scene, from, to, from.point, {0, 0, 1}));
    EXPECT_EQ(path.front(), from);
    EXPECT_EQ(path.back(), to);
    EXPECT_TRUE(consecutive_share_triangles(scene, path));
    EXPECT_LT(max_distance_to_plane(path, from.point, {0, 0, 1}), 1e-6);  // float hits
    EXPECT_NEAR(polyline_length(path), 0.6, 1e-6);
    const bool corner = std::any_of(path.begin(), path.end(), [](const SurfaceHit& h) {
      return length(h.point - Vec3d{1, 1, 0.5}) < 1e-6;
    });
    EXPECT_TRUE(corner) << "not through the shared edge";
  }
  // The stroke's walk, from an eye in that plane that sees both faces: the same way.
  const Camera eye = looking({3, -1, 0.5}, {1, 1, 0.5});
  std::vector<SurfaceHit> swept;
  ASSERT_NO_THROW(swept = walk_swept(scene, a, b, eye));
  EXPECT_TRUE(consecutive_share_triangles(scene, swept));
  EXPECT_NEAR(polyline_length(swept), 0.6, 1e-6);
}

/// A UV sphere without the triangles whose centre is within `radius` of (1, 0, 0).
TriangleMesh holed_sphere(double radius) {
  TriangleMesh m = testing::uv_sphere(24, 48);
  std::vector<std::array<std::uint32_t, 3>> kept;
  for (const auto& t : m.triangles) {
    const Vec3d c =
        (Vec3d(m.positions[t[0]]) + Vec3d(m.positions[t[1]]) + Vec3d(m.positions[t[2]])) / 3.0;
    if (length(c - Vec3d{1, 0, 0}) > radius) kept.push_back(t);
  }
  m.triangles = kept;
  return m;
}

/// The sphere point at longitude `degrees` (from +x towards +y), a little above the equator.
Vec3d at_longitude(double degrees) {
  const double r = degrees * std::numbers::pi / 180;
  return normalize(Vec3d{std::cos(r), std::sin(r), 0.031});
}

// The pen swept over a hole between two samples: within the wedge of their rays the section
// ends at the hole, so there is no path, not one the long way round the back of the sphere.
TEST(SurfacePathSweepTest, SweptWalkDoesNotGoRoundAHole) {
  Scene scene;
  scene.add_mesh(std::make_shared<TriangleMesh>(holed_sphere(0.2)));
  const Camera camera = looking({5, 0, 0.2}, {0, 0, 0});
  const SurfaceHit a = hit_towards(scene, camera.position, at_longitude(-22));
  const SurfaceHit b = hit_towards(scene, camera.position, at_longitude(22));
  try {
    const auto path = walk_swept(scene, a, b, camera);
    FAIL() << "walked past the hole, " << polyline_length(path) << " long";
  } catch (const PathError& e) {
    EXPECT_NE(std::string(e.what()).find("leaves the mesh"), std::string::npos) << e.what();
  }
  // Nor the straight cut of imported points (the plane holding their mean normal).
  const Vec3d n = cross(b.point - a.point, a.normal + b.normal);
  try {
    const auto path = walk_between(scene, a, b, a.point, n);
    FAIL() << "walked past the hole, " << polyline_length(path) << " long";
  } catch (const PathError& e) {
    EXPECT_NE(std::string(e.what()).find("leaves the mesh"), std::string::npos) << e.what();
  }
}

// A hole beside the path changes nothing: the path is the short arc between the hits. The
// stroke's walk leaves the wedge before it gets to the hole the other way; the straight cut of
// imported points runs into it, and goes on the way that gets through.
TEST(SurfacePathSweepTest, SweptWalkIgnoresAHoleBesideIt) {
  Scene scene;
  scene.add_mesh(std::make_shared<TriangleMesh>(holed_sphere(0.2)));
  for (const bool parallel : {false, true}) {
    SCOPED_TRACE(parallel ? "parallel" : "perspective");
    const Camera camera = looking({5, 0, 0.2}, {0, 0, 0}, parallel);
    const SurfaceHit a = hit_towards(scene, camera.position, at_longitude(17));
    const SurfaceHit b = hit_towards(scene, camera.position, at_longitude(40));
    for (const bool backwards : {false, true}) {
      const SurfaceHit& from = backwards ? b : a;
      const SurfaceHit& to = backwards ? a : b;
      std::vector<SurfaceHit> path;
      ASSERT_NO_THROW(path = walk_swept(scene, from, to, camera));
      EXPECT_TRUE(consecutive_share_triangles(scene, path));
      const double arc = std::acos(dot(normalize(a.point), normalize(b.point)));
      EXPECT_LT(polyline_length(path), arc * 1.05);
      EXPECT_GT(polyline_length(path), length(b.point - a.point));
      const Vec3d n = cross(to.point - from.point, from.normal + to.normal);
      ASSERT_NO_THROW(path = walk_between(scene, from, to, from.point, n));
      EXPECT_TRUE(consecutive_share_triangles(scene, path));
      EXPECT_LT(polyline_length(path), arc * 1.05);
    }
  }
}

/// A strip along y over [0, 1] whose profile in x-z runs through `corners`, each profile
/// segment and the width cut into `pieces`.
TriangleMesh extruded(const std::vector<std::array<double, 2>>& corners, int pieces) {
  std::vector<std::array<double, 2>> profile{corners[0]};
  for (std::size_t s = 1; s < corners.size(); ++s)
    for (int k = 1; k <= pieces; ++k) {
      const double t = static_cast<double>(k) / pieces;
      profile.push_back({corners[s - 1][0] + (corners[s][0] - corners[s - 1][0]) * t,
                         corners[s - 1][1] + (corners[s][1] - corners[s - 1][1]) * t});
    }
  TriangleMesh m;
  const auto columns = static_cast<std::uint32_t>(profile.size());
  for (int row = 0; row <= pieces; ++row)
    for (const auto& p : profile)
      m.positions.push_back(Vec3f(Vec3d{p[0], static_cast<double>(row) / pieces, p[1]}));
  for (std::uint32_t row = 0; row < static_cast<std::uint32_t>(pieces); ++row)
    for (std::uint32_t c = 0; c + 1 < columns; ++c) {
      const std::uint32_t v = row * columns + c;
      m.triangles.push_back({v, v + 1, v + columns + 1});
      m.triangles.push_back({v, v + columns + 1, v + columns});
    }
  return m;
}

/// A strip folded like a Z seen from above: flat at z = 0 up to x = `fold`, back under itself
/// to x = 0.9, then on to x = 2 rising to z = 0.1.
TriangleMesh z_fold(double fold, int pieces) {
  return extruded({{0, 0}, {fold, 0}, {0.9, 0.05}, {2, 0.1}}, pieces);
}

// A narrow groove 1 deep between two samples 0.2 apart: the pen swept over all of it, so the
// walk goes down and up again, however far that is from the straight line between them.
TEST(SurfacePathSweepTest, SweptWalkFollowsADeepGroove) {
  Scene scene;
  scene.add_mesh(std::make_shared<TriangleMesh>(
      extruded({{0, 0}, {0.45, 0}, {0.5, -1}, {0.55, 0}, {1, 0}}, 10)));
  for (const bool parallel : {false, true}) {
    SCOPED_TRACE(parallel ? "parallel" : "perspective");
    const Camera camera = looking({0.5, 0.5, 5}, {0.5, 0.5, 0}, parallel);
    const SurfaceHit a = hit_towards(scene, camera.position, {0.4, 0.43, 0});
    const SurfaceHit b = hit_towards(scene, camera.position, {0.6, 0.47, 0});
    std::vector<SurfaceHit> path;
    ASSERT_NO_THROW(path = walk_swept(scene, a, b, camera));
    EXPECT_TRUE(consecutive_share_triangles(scene, path));
    double deepest = 0;
    for (const SurfaceHit& p : path)
      deepest = std::min(deepest, p.point.z);
    EXPECT_LT(deepest, -0.99);
    EXPECT_NEAR(polyline_length(path), 0.1 + 2 * std::hypot(0.05, 1.0), 0.01);
  }
}

// Seen from above, the hit before the fold is on the bottom layer and the one after it on the
// top layer: the surface joins them only round the fold, outside the strip the pen swept. A
// fold within a couple of triangles of the hits (as in scans) is walked round; a deep one,
// hidden under many triangles, is not.
TEST(SurfacePathSweepTest, SweptWalkGoesRoundASmallFoldOnly) {
  const Camera camera = looking({1, 0.5, 5}, {1, 0.5, 0}, true);
  const auto hits = [&](const Scene& scene) {
    return std::pair{hit_towards(scene, {0.85, 0.37, 5}, {0.85, 0.37, 0}),
                     hit_towards(scene, {0.95, 0.41, 5}, {0.95, 0.41, 0})};
  };
  {
    Scene scene;
    scene.add_mesh(std::make_shared<TriangleMesh>(z_fold(1.0, 2)));
    const auto [a, b] = hits(scene);
    ASSERT_NEAR(a.point.z, 0, 1e-6);
    ASSERT_GT(b.point.z, 0.05);
    std::vector<SurfaceHit> path;
    ASSERT_NO_THROW(path = walk_swept(scene, a, b, camera));
    EXPECT_EQ(path.back(), b);
    EXPECT_TRUE(consecutive_share_triangles(scene, path));
    EXPECT_LT(max_distance_to_plane(path, a.point, cross(b.point - a.point, {0, 0, 1})), 1e-9);
    double reach = 0;
    for (const SurfaceHit& p : path)
      reach = std::max(reach, p.point.x);
    EXPECT_GT(reach, 0.99) << "not round the fold";
    EXPECT_GT(polyline_length(path), 2 * length(b.point - a.point));
  }
  {
    Scene scene;
    scene.add_mesh(std::make_shared<TriangleMesh>(z_fold(1.5, 20)));
    const auto [a, b] = hits(scene);
    ASSERT_GT(b.point.z, 0.05);
    try {
      const auto path = walk_swept(scene, a, b, camera);
      FAIL() << "walked round a deep fold, " << polyline_length(path) << " long";
    } catch (const PathError& e) {
      EXPECT_NE(std::string(e.what()).find("not connected"), std::string::npos) << e.what();
    }
  }
}

// A scan's doubled face: a triangle and its copy (the same vertices, the other winding) hold
// the same points. A walk from one to the other goes straight, not out to an edge and back.
TEST(SurfacePathSweepTest, WalkBetweenATriangleAndItsCopyIsStraight) {
  TriangleMesh m = testing::grid(4);
  const auto t = m.triangles[0];  // on the border y = 0, which only the copy shares
  m.triangles.push_back({t[0], t[2], t[1]});
  const auto copy = static_cast<std::int64_t>(m.triangles.size() - 1);
  GridScene g(4);
  g.scene = Scene();
  g.surface = g.scene.add_mesh(std::make_shared<TriangleMesh>(m));
  const SurfaceHit from = g.at(0.15, 0.05);
  ASSERT_EQ(from.triangle, 0);
  SurfaceHit to = g.at(0.2, 0.03);
  ASSERT_EQ(to.triangle, 0);
  const double b1 = to.b1, b2 = to.b2;  // corners 1 and 2 are the copy's 2 and 1
  to.triangle = copy;
  to.b1 = b2;
  to.b2 = b1;
  to = *g.scene.reattach(to);
  to.t = 0;
  const Vec3d cut = cross(to.point - from.point, Vec3d{0, 0, 1});
  const auto path = walk_between(g.scene, from, to, from.point, cut);
  ASSERT_EQ(path.size(), 3u);
  EXPECT_EQ(path[1].triangle, 0);  // `to` bound to the triangle the path is in
  EXPECT_LT(length(path[1].point - to.point), 1e-12);
  EXPECT_TRUE(consecutive_share_triangles(g.scene, path));
  EXPECT_NEAR(polyline_length(path), length(to.point - from.point), 1e-12);
}

// Two small spheres in one mesh: the plane through points on both meets each in a loop, and
// the walk round the first loop comes back to where it started without reaching the other.
// It stops there, saying so, instead of going round until max_triangles.
TEST(SurfacePathSweepTest, WalkToAnotherPieceStopsWhenItGoesRound) {
  TriangleMesh m = testing::uv_sphere(12, 24, 0.2f);
  const TriangleMesh other = testing::uv_sphere(12, 24, 0.2f, {1, 0, 0});
  const auto base = static_cast<std::uint32_t>(m.positions.size());
  m.positions.insert(m.positions.end(), other.positions.begin(), other.positions.end());
  for (auto t : other.triangles)
    m.triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
  Scene scene;
  scene.add_mesh(std::make_shared<TriangleMesh>(m));
  const SurfaceHit a = hit_towards(scene, {0, -3, 0.05}, {0, 0, 0.05});
  const SurfaceHit b = hit_towards(scene, {1, -3, 0.05}, {1, 0, 0.05});
  try {
    (void)walk_between(scene, a, b, a.point, {0, 0, 1}, 1000000);
    FAIL() << "walked from one sphere to the other";
  } catch (const PathError& e) {
    EXPECT_NE(std::string(e.what()).find("goes round"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace sketch
