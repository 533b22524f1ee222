// SPDX-License-Identifier: BSD-3-Clause
// transfer_document: annotations on one sphere mesh moved onto another version of it (finer,
// with a hole, turned inside out, or moved by a known rigid transform).
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <numbers>
#include <vector>

#include "../test_meshes.h"
#include "sketch/annotations/transfer.h"
#include "sketch/mesh/ply_file.h"
#include "surface_path_test_support.h"

namespace sketch {
namespace {

std::shared_ptr<TriangleMesh> sphere(int rings, int segments) {
  return std::make_shared<TriangleMesh>(testing::uv_sphere(rings, segments));
}

/// The old version of the scan (mesh 0 of the scene and the document).
struct OldScan {
  std::shared_ptr<TriangleMesh> mesh = sphere(16, 32);
  Scene scene;
  Document doc;
  OldScan() {
    scene.add_mesh(mesh);
    DocumentMesh m;
    m.path = "old.ply";
    m.hash = "fnv1a64:0000000000000001";
    doc.meshes.push_back(m);
  }
  SurfaceHit on(const Vec3d& p) const {
    SurfaceHit h = scene.snap(p)->hit;
    h.t = 0;
    return h;
  }
  /// Landmarks at the unit points of `directions`, bound to the old mesh.
  void add_landmarks(const std::vector<Vec3d>& directions) {
    Markup m;
    m.info.id = doc.take_id();
    m.info.label = "skull";
    for (std::size_t i = 0; i < directions.size(); ++i)
      m.points.push_back({"p" + std::to_string(i), on(normalize(directions[i]))});
    doc.markups.push_back(m);
  }
};

const std::vector<Vec3d> kDirections{{1, 0.2, 0.3},    {-0.4, 1, 0.1},  {0.3, -0.2, -1},
                                     {-1, -1, 0.5},    {0.1, 0.7, 0.7}, {0.6, -0.8, 0.05},
                                     {-0.2, 0.1, -0.9}};

/// The binding holds: the point is the target's triangle at the barycentrics.
void expect_bound(const Scene& target, const SurfaceHit& h) {
  ASSERT_EQ(h.surface, 0);
  ASSERT_GE(h.triangle, 0);
  const std::optional<SurfaceHit> now = target.reattach(h);
  ASSERT_TRUE(now);
  EXPECT_LT(length(now->point - h.point), 1e-9);
  EXPECT_GT(std::abs(dot(now->normal, h.normal)), 0.999);
}

TEST(Transfer, LandmarksMoveOntoAFinerSphereWithinTheMeshesDistance) {
  OldScan old;
  old.add_landmarks(kDirections);
  Scene target;
  target.add_mesh(sphere(64, 128));
  const Document before = old.doc;
  const TransferReport r = transfer_document(old.doc, 0, &old.scene, target, 0, {});
  EXPECT_EQ(r.transferred, kDirections.size());
  EXPECT_EQ(r.flagged, 0u);
  // Both meshes lie inside the unit sphere with their vertices on it: a point of the old one is
  // no farther from the new one than the old one's sagitta (1 - cos of half a face diagonal).
  const double hausdorff = 1 - std::cos(std::numbers::pi / 16 * std::sqrt(2.0) / 2);
  EXPECT_LE(r.max_residual, hausdorff);
  EXPECT_GT(r.max_residual, 0);
  EXPECT_LE(r.median_residual, r.max_residual);
  EXPECT_NEAR(r.max_distance, 0.01 * length(Vec3d{2, 2, 2}), 1e-3);
  const Markup& m = old.doc.markups[0];
  for (std::size_t i = 0; i < m.points.size(); ++i) {
    expect_bound(target, *m.points[i].position);
    EXPECT_LE(length(m.points[i].position->point - before.markups[0].points[i].position->point),
              hausdorff);
    EXPECT_EQ(r.points[i].annotation, m.info.id);
    EXPECT_EQ(r.points[i].index, i);
  }
  EXPECT_TRUE(old.doc.meshes[0].hash.empty());  // no file given: unknown
}

TEST(Transfer, APointFartherThanTheMaximumIsFlaggedAndKeptWhereItWas) {
  OldScan old;
  old.add_landmarks({{0, 0, 1}, {1, 0, 0}});  // the north pole, and a point on the equator
  // The new scan lost its north cap (a hole: the pole fan and the first band of quads).
  auto holed = sphere(16, 32);
  holed->triangles.erase(holed->triangles.begin(), holed->triangles.begin() + 3 * 32);
  Scene target;
  target.add_mesh(holed);
  TransferOptions options;
  options.max_distance = 0.05;
  const Document before = old.doc;
  const TransferReport r = transfer_document(old.doc, 0, &old.scene, target, 0, options);
  EXPECT_EQ(r.transferred, 1u);
  ASSERT_EQ(r.flagged, 1u);
  EXPECT_EQ(r.points[0].outcome, TransferOutcome::too_far);
  EXPECT_EQ(r.points[0].label, "skull");
  ASSERT_TRUE(r.points[0].residual);
  EXPECT_GT(*r.points[0].residual, 0.05);
  const SurfaceHit& pole = *old.doc.markups[0].points[0].position;
  EXPECT_EQ(pole.point, before.markups[0].points[0].position->point);
  EXPECT_EQ(pole.surface, kViewPlane);
  expect_bound(target, *old.doc.markups[0].points[1].position);
  EXPECT_EQ(r.points[1].outcome, TransferOutcome::moved);
}

TEST(Transfer, ANewSurfaceFacingTheOtherWayIsRejected) {
  OldScan old;
  old.add_landmarks(kDirections);
  auto flipped = sphere(16, 32);
  for (auto& t : flipped->triangles)
    std::swap(t[1], t[2]);
  Scene target;
  target.add_mesh(flipped);
  const TransferReport r = transfer_document(old.doc, 0, &old.scene, target, 0, {});
  EXPECT_EQ(r.transferred, 0u);
  EXPECT_EQ(r.flagged, kDirections.size());
  for (const TransferredPoint& p : r.points) {
    EXPECT_EQ(p.outcome, TransferOutcome::normal_flips);
    EXPECT_GT(p.normal_angle_deg, 170);
  }
  // With a wide enough angle they move (the same triangles, residual 0).
  TransferOptions any;
  any.max_normal_angle_deg = 180;
  OldScan again;
  again.add_landmarks(kDirections);
  EXPECT_EQ(transfer_document(again.doc, 0, &again.scene, target, 0, any).flagged, 0u);
}

/// The old scan's landmarks transferred onto a copy of it moved by `t` (given as the
/// registration): the copy, its scene, the document before, and the report.
struct MovedCopy {
  OldScan old;
  std::shared_ptr<TriangleMesh> moved = sphere(16, 32);
  Scene target;
  Document before;
  TransferReport report;
  explicit MovedCopy(const AffineTransform& t) {
    old.add_landmarks(kDirections);
    for (Vec3f& p : moved->positions)
      p = Vec3f(t.apply_point(Vec3d(p)));
    target.add_mesh(moved);
    TransferOptions options;
    options.transform = t;
    before = old.doc;
    report = transfer_document(old.doc, 0, &old.scene, target, 0, options);
  }
};

TEST(Transfer, ARigidTransformMovesThePointsExactly) {
  const AffineTransform t =
      AffineTransform::translation({10, -3, 2}) * AffineTransform::rotation({1, 2, 3}, 37);
  const MovedCopy c(t);
  const OldScan& old = c.old;
  const Scene& target = c.target;
  const Document& before = c.before;
  const TransferReport& r = c.report;
  EXPECT_EQ(r.transferred, kDirections.size());
  EXPECT_EQ(r.flagged, 0u);
  EXPECT_LT(r.max_residual, 1e-5);  // float vertices
  for (std::size_t i = 0; i < kDirections.size(); ++i) {
    const SurfaceHit& h = *old.doc.markups[0].points[i].position;
    expect_bound(target, h);
    EXPECT_LT(length(h.point - t.apply_point(before.markups[0].points[i].position->point)), 1e-5);
    // The same place of the same triangle (or of a neighbour, on their edge): only moved.
    EXPECT_TRUE(path_testing::in_triangle(target, 0, before.markups[0].points[i].position->triangle,
                                          h.point, 1e-5));
  }
}

TEST(Transfer, AStretchedAndShearedCopyKeepsEveryBinding) {
  // Not rigid: x stretched 3 times, z squashed to 0.3, x sheared by y. Barycentrics survive an
  // affine map, so each point lands on its own triangle of the new mesh, where the map puts it;
  // normals go by the inverse transpose (by the matrix itself, six of the seven would be 48°
  // to 72° off their new triangle's, five past the 60° limit).
  AffineTransform t;
  t.m = {3, 0.8, 0, 1, 0, 1, 0, -2, 0, 0, 0.3, 4};
  const MovedCopy c(t);
  const OldScan& old = c.old;
  const Scene& target = c.target;
  const Document& before = c.before;
  const TransferReport& r = c.report;
  const std::shared_ptr<TriangleMesh>& moved = c.moved;
  EXPECT_EQ(r.transferred, kDirections.size());
  EXPECT_EQ(r.flagged, 0u);
  EXPECT_LT(r.max_residual, 1e-5);
  for (std::size_t i = 0; i < kDirections.size(); ++i) {
    const SurfaceHit& was = *before.markups[0].points[i].position;
    const SurfaceHit& h = *old.doc.markups[0].points[i].position;
    expect_bound(target, h);
    EXPECT_LT(length(h.point - t.apply_point(was.point)), 1e-5);
    EXPECT_TRUE(path_testing::in_triangle(target, 0, was.triangle, h.point, 1e-5));
    // The new triangle's normal, facing the way the old point did.
    const auto& k = moved->triangles[static_cast<std::size_t>(h.triangle)];
    const Vec3d p0(moved->positions[k[0]]), p1(moved->positions[k[1]]), p2(moved->positions[k[2]]);
    const Vec3d facet = normalize(cross(p1 - p0, p2 - p0));
    EXPECT_GT(std::abs(dot(h.normal, facet)), 0.9999);
    EXPECT_GT(dot(h.normal, t.apply_normal(was.normal)), 0);
  }
}

TEST(Transfer, ACurveIsWalkedAgainOnTheNewMesh) {
  OldScan old;
  SurfaceCurve c;
  c.info.id = old.doc.take_id();
  c.info.label = "ridge";
  c.origin = "geodesic";
  for (int i = 0; i <= 8; ++i) {
    const double a = 0.2 * i;
    const SurfaceHit b = old.on({std::cos(a), std::sin(a), 0.3});
    if (c.path.points.empty()) {
      c.path.points.push_back(b);
      continue;
    }
    const SurfaceHit prev = c.path.points.back();
    const auto steps =
        walk_between(old.scene, prev, b, prev.point, cross(b.point - prev.point, prev.normal));
    c.path.points.insert(c.path.points.end(), steps.begin() + 1, steps.end());
  }
  old.doc.curves.push_back(c);
  const double old_length = c.path.length();
  Scene target;
  target.add_mesh(sphere(48, 96));
  const TransferReport r = transfer_document(old.doc, 0, &old.scene, target, 0, {});
  EXPECT_EQ(r.flagged, 0u);
  EXPECT_EQ(r.transferred, c.path.points.size());
  EXPECT_EQ(r.straight_joins, 0u);
  const SurfacePath& path = old.doc.curves[0].path;
  EXPECT_GT(path.points.size(), c.path.points.size());
  EXPECT_TRUE(path_testing::consecutive_share_triangles(target, path.points));
  for (const SurfaceHit& h : path.points)
    expect_bound(target, h);
  EXPECT_NEAR(path.length(), old_length, 0.02 * old_length);
}

TEST(Transfer, ADrawnStrokeKeepsItsSamplesAndPaths) {
  OldScan old;
  Stroke s;
  s.camera.position = {0.3, 0.2, 5};
  s.camera.viewport_width = 400;
  s.camera.viewport_height = 300;
  for (int i = 0; i < 60; ++i) {
    const double a = 1.5 * std::numbers::pi * i / 60;
    s.samples.push_back({200 + 70 * std::cos(a), 150 + 70 * std::sin(a), 0.7, 0, 0, 0.01 * i});
  }
  DrawnStroke drawn = draw_stroke(old.scene, s);
  drawn.info.id = old.doc.take_id();
  ASSERT_EQ(drawn.paths.size(), 1u);
  old.doc.strokes.push_back(drawn);
  Scene target;
  target.add_mesh(sphere(40, 80));
  const TransferReport r = transfer_document(old.doc, 0, &old.scene, target, 0, {});
  EXPECT_EQ(r.transferred, drawn.projection.hit_count());
  EXPECT_EQ(r.flagged, 0u);
  EXPECT_EQ(r.dropped_paths, 0u);
  const DrawnStroke& now = old.doc.strokes[0];
  for (const auto& p : now.projection.points)
    expect_bound(target, *p);
  ASSERT_FALSE(now.paths[0].points.empty());
  EXPECT_TRUE(path_testing::consecutive_share_triangles(target, now.paths[0].points));
  EXPECT_NEAR(now.paths[0].length(), drawn.paths[0].length(), 0.02 * drawn.paths[0].length());
  EXPECT_NEAR(now.length(), drawn.length(), 0.02 * drawn.length());
}

TEST(Transfer, BadArgumentsLeaveTheDocumentUnchanged) {
  OldScan old;
  old.add_landmarks(kDirections);
  Scene target;
  target.add_mesh(sphere(16, 32));
  const Document before = old.doc;
  TransferOptions singular;
  singular.transform = AffineTransform::scaling(0);
  EXPECT_THROW(transfer_document(old.doc, 0, &old.scene, target, 0, singular),
               std::invalid_argument);
  EXPECT_THROW(transfer_document(old.doc, 1, &old.scene, target, 0, {}), std::invalid_argument);
  EXPECT_THROW(transfer_document(old.doc, 0, &old.scene, target, 1, {}), std::invalid_argument);
  EXPECT_EQ(old.doc.markups[0].points, before.markups[0].points);
}

/// A coarser copy by vertex clustering: vertices in one cube of side `cell` merge at their mean;
/// triangles that collapse are dropped.
std::shared_ptr<TriangleMesh> clustered(const TriangleMesh& mesh, double cell) {
  auto out = std::make_shared<TriangleMesh>();
  out->origin = mesh.origin;
  std::map<std::array<long long, 3>, std::uint32_t> cells;
  std::vector<std::uint32_t> index(mesh.positions.size());
  std::vector<Vec3d> sums;
  std::vector<int> counts;
  for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
    const Vec3d p(mesh.positions[i]);
    const std::array<long long, 3> key{std::llround(std::floor(p.x / cell)),
                                       std::llround(std::floor(p.y / cell)),
                                       std::llround(std::floor(p.z / cell))};
    auto [it, added] = cells.emplace(key, static_cast<std::uint32_t>(sums.size()));
    if (added) sums.push_back({}), counts.push_back(0);
    sums[it->second] = sums[it->second] + p;
    ++counts[it->second];
    index[i] = it->second;
  }
  for (std::size_t k = 0; k < sums.size(); ++k)
    out->positions.push_back(Vec3f(sums[k] / static_cast<double>(counts[k])));
  for (const auto& t : mesh.triangles) {
    const std::array<std::uint32_t, 3> u{index[t[0]], index[t[1]], index[t[2]]};
    if (u[0] != u[1] && u[1] != u[2] && u[0] != u[2]) out->triangles.push_back(u);
  }
  return out;
}

TEST(TransferDragon, LandmarksOntoADecimatedAndOntoAMovedCopy) {
  auto dragon = std::make_shared<TriangleMesh>(read_ply_file(SKETCH_SAMPLE_DIR "/dragon.ply"));
  Scene scene;
  scene.add_mesh(dragon);
  Document doc;
  doc.meshes.push_back({"dragon.ply", {}, "", nullptr});
  Markup m;
  m.info.id = doc.take_id();
  m.info.label = "dragon";
  for (std::size_t k = 0; k < dragon->triangles.size(); k += 1000) {
    SurfaceHit h;
    h.surface = 0;
    h.triangle = static_cast<std::int64_t>(k);
    h.b1 = h.b2 = 1.0 / 3;
    h = *scene.reattach(h);
    m.points.push_back({"", h});
  }
  doc.markups.push_back(m);
  const double diagonal = length(dragon->world_bounds().upper - dragon->world_bounds().lower);

  // Decimated: vertex clustering at 0.5% of the diagonal.
  auto coarse = clustered(*dragon, 0.005 * diagonal);
  Scene target;
  target.add_mesh(coarse);
  Document copy = doc;
  const TransferReport r = transfer_document(copy, 0, &scene, target, 0, {});
  std::printf(
      "dragon (%zu triangles, diagonal %.4g) -> clustered copy (%zu triangles): %zu points: %s "
      "(max distance %.4g)\n",
      dragon->triangles.size(), diagonal, coarse->triangles.size(), m.points.size(),
      r.summary_line().c_str(), r.max_distance);
  EXPECT_LE(r.max_residual, r.max_distance);
  EXPECT_LT(r.flagged, m.points.size() / 10);
  EXPECT_LT(r.median_residual, 0.005 * diagonal);

  // Moved by a known rigid transform.
  const AffineTransform t =
      AffineTransform::translation({0.3, -0.1, 0.05}) * AffineTransform::rotation({1, 1, 0}, 25);
  auto moved = std::make_shared<TriangleMesh>(*dragon);
  for (std::size_t i = 0; i < moved->positions.size(); ++i)
    moved->positions[i] = Vec3f(t.apply_point(dragon->world_position(i)) - moved->origin);
  Scene moved_scene;
  moved_scene.add_mesh(moved);
  TransferOptions options;
  options.transform = t;
  copy = doc;
  const TransferReport rt = transfer_document(copy, 0, &scene, moved_scene, 0, options);
  std::printf("dragon -> rigidly moved copy: %s\n", rt.summary_line().c_str());
  EXPECT_EQ(rt.flagged, 0u);
  EXPECT_LT(rt.max_residual, 1e-5 * diagonal);
}

}  // namespace
}  // namespace sketch
