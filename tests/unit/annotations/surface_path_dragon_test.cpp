// SPDX-License-Identifier: BSD-3-Clause
// Bound paths of random strokes on the bundled dragon scan (resources/sample/dragon.ply), a real
// scan with edges shared by four triangles, doubled faces, folds and layers that cross: nearly
// every stroke whose samples all land on it gets a path, and none goes the long way round.
#include <cstdio>

#include "sketch/mesh/ply_file.h"
#include "surface_path_test_support.h"

namespace sketch {
namespace {

using namespace path_testing;

/// Uniform in [0, 1) from the generator's raw bits (the same on every standard library).
double unit(std::mt19937& rng) {
  return rng() / 4294967296.0;
}

TEST(SurfacePathDragonTest, RandomStrokesGetShortPaths) {
  auto mesh = std::make_shared<TriangleMesh>(read_ply_file(SKETCH_SAMPLE_DIR "/dragon.ply"));
  Scene scene;
  const int surface = scene.add_mesh(mesh);
  const WorldBounds bounds = mesh->world_bounds();
  const Vec3d centre = (bounds.lower + bounds.upper) * 0.5;
  const double radius = 0.5 * length(bounds.upper - bounds.lower);
  std::mt19937 rng(7);
  int strokes = 0, tried = 0, without_path = 0, long_paths = 0;
  double worst = 0;
  std::string first_error;
  while (strokes < 400 && tried < 4000) {
    ++tried;
    // A camera round the dragon looking at it, one in five parallel.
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
    // A loop, a line or a wave of 20 to 200 samples, 10 to 100 pixels across.
    const double cx = 200 + 400 * unit(rng), cy = 150 + 300 * unit(rng);
    const int n = 20 + static_cast<int>(181 * unit(rng));
    const int shape = static_cast<int>(3 * unit(rng));
    const double size = 10 + 90 * unit(rng), a0 = 2 * std::numbers::pi * unit(rng);
    for (int i = 0; i < n; ++i) {
      const double t = static_cast<double>(i) / (n - 1), a = a0 + 2 * std::numbers::pi * i / n;
      const double along = size * (t - 0.5), across = shape == 2 ? 0.2 * size * std::sin(6 * t) : 0;
      const double x = shape == 0 ? cx + 0.5 * size * std::cos(a)
                                  : cx + along * std::cos(a0) - across * std::sin(a0);
      const double y = shape == 0 ? cy + 0.35 * size * std::sin(a)
                                  : cy + along * std::sin(a0) + across * std::cos(a0);
      stroke.samples.push_back({x, y, 1, 0, 0, 0.01 * i});
    }
    const ProjectedStroke projection = project_stroke(scene, stroke);
    if (projection.pieces.size() != 1 || projection.pieces[0].size() != stroke.samples.size())
      continue;  // off the dragon somewhere, or across a silhouette
    ++strokes;
    double hits = 0;
    for (std::size_t i = 1; i < projection.points.size(); ++i)
      hits += length(projection.points[i]->point - projection.points[i - 1]->point);
    SurfacePath path;
    try {
      path = trace_piece(scene, projection, projection.pieces[0], camera);
    } catch (const PathError& e) {
      ++without_path;
      if (first_error.empty()) first_error = e.what();
      continue;
    }
    SCOPED_TRACE("stroke " + std::to_string(strokes) + " (try " + std::to_string(tried) + ")");
    ASSERT_EQ(path.points.front().point, projection.points.front()->point);
    ASSERT_EQ(path.points.back().point, projection.points.back()->point);
    ASSERT_TRUE(consecutive_share_triangles(scene, path.points));
    for (const SurfaceHit& p : path.points) {
      ASSERT_EQ(p.surface, surface);
      ASSERT_LT(length(p.point - scene.reattach(p)->point), 1e-12);
    }
    const double ratio = path.length() / hits;
    worst = std::max(worst, ratio);
    long_paths += ratio > 1.5;
    if (shape == 0) {  // a loop: its ends join too
      SurfacePath closed = path;
      try {
        close_path(scene, closed);
        ASSERT_TRUE(consecutive_share_triangles(scene, closed.points));
        const double chord = length(path.points.back().point - path.points.front().point);
        long_paths += closed.length() - path.length() > 5 * chord + 1e-9;  // not round the head
      } catch (const PathError& e) {
        ++without_path;
        if (first_error.empty()) first_error = e.what();
      }
    }
  }
  std::printf("%d strokes on the dragon, %d without a path, longest path %.3f x its hits\n",
              strokes, without_path, worst);
  ASSERT_EQ(strokes, 400);
  // Before the walks crossed edges of four triangles and kept to the pen's sweep, about one
  // stroke in five had no path and one in sixty went the long way round (2.5 to 30 times its
  // hits' length).
  EXPECT_LE(without_path, 4) << "first error: " << first_error;
  EXPECT_EQ(long_paths, 0) << "longest " << worst;
}

}  // namespace
}  // namespace sketch
