// SPDX-License-Identifier: BSD-3-Clause
// Drawn strokes' bound paths (trace_piece) and closing strokes whose ends meet.
#include "surface_path_test_support.h"

namespace sketch {
namespace {

using namespace path_testing;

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
