// SPDX-License-Identifier: GPL-3.0-or-later
// The shared ray-set module (tools/ray_sets) checked with exact geometry: edge and vertex rays
// pass through the point they are aimed at, stroke rays share one eye per stroke, and the same
// seed gives the same rays while another seed gives others.
#include <gtest/gtest.h>

#include <CGAL/Exact_rational.h>

#include <algorithm>
#include <cstring>
#include <string>
#include <vector>

#include "exact_reference.h"
#include "ray_sets/ray_set.h"
#include "sketch/mesh/off_file.h"
#include "synthetic_meshes.h"

namespace sketch::validation {
namespace {

using Q = CGAL::Exact_rational;

std::vector<TriangleMesh> test_meshes() {
  std::vector<TriangleMesh> out;
  for (const char* name : {"elephant", "cube", "hole"})
    out.push_back(read_off_file(std::string(SKETCH_VALIDATION_MESH_DIR) + "/" + name + ".off"));
  out.push_back(jittered_sphere(30, 40, 0.3, {1000, -500, 250}, 2.0, 21));
  out.push_back(lattice_height_field(24, {0, 0, 0}, 22));
  return out;
}

/// Exactly: origin + direction == target (no rounding: rational arithmetic on the floats).
bool exactly_through(const Ray& ray, const Vec3d& target) {
  for (int i = 0; i < 3; ++i)
    if (Q(ray.origin[i]) + Q(ray.direction[i]) != Q(target[i])) return false;
  return true;
}

/// Distance from p to the segment [a, b], and from p to the line of the ray (in double).
double segment_distance(const Vec3d& p, const Vec3d& a, const Vec3d& b) {
  const Vec3d ab = b - a;
  const double s = std::clamp(dot(p - a, ab) / dot(ab, ab), 0.0, 1.0);
  return length(p - (a + ab * s));
}
double line_distance(const Ray& ray, const Vec3d& p) {
  const Vec3d o(ray.origin), d = normalize(Vec3d(ray.direction));
  const Vec3d op = p - o;
  return length(op - d * dot(op, d));
}

/// Float rounding of coordinates of size `magnitude`, with a margin.
double rounding(double magnitude) {
  return 8 * 0x1.0p-24 * magnitude;
}

double magnitude(const TriangleMesh& mesh) {
  const BBox b = mesh.bounds();
  return std::max(length(Vec3d(b.lower)), length(Vec3d(b.upper))) + length(Vec3d(b.diagonal()));
}

bool contains(const TriangleMesh& mesh, std::uint32_t k, std::uint32_t v) {
  const auto& t = mesh.triangles[k];
  return t[0] == v || t[1] == v || t[2] == v;
}

/// The aimed edge's point lies on the edge (within the rounding of a + s (b - a)), and both
/// neighbours contain the edge.
void expect_on_edge(const TriangleMesh& mesh, const rays::RaySet& set, std::size_t i) {
  const auto [a, b] = set.edge_vertices[i];
  const Vec3d pa(mesh.positions[a]), pb(mesh.positions[b]);
  EXPECT_LE(segment_distance(set.targets[i], pa, pb), rounding(length(pa) + length(pb)))
      << "ray " << i << ": target off its edge " << a << "-" << b;
  for (std::uint32_t k : set.neighbours[i])
    EXPECT_TRUE(contains(mesh, k, a) && contains(mesh, k, b))
        << "ray " << i << ": triangle " << k << " does not contain the edge";
}

TEST(RaySets, FacingEdgeRaysExactlyMeetANeighbourOfTheirEdge) {
  for (const TriangleMesh& mesh : test_meshes()) {
    const ExactReference ref(mesh);
    const rays::RaySet set = rays::facing_edge_rays(mesh, 2000);
    ASSERT_FALSE(set.rays.empty());
    ASSERT_EQ(set.targets.size(), set.rays.size());
    ASSERT_EQ(set.neighbours.size(), set.rays.size());
    const double tol = rounding(magnitude(mesh));
    for (std::size_t i = 0; i < set.rays.size(); ++i) {
      const Ray& r = set.rays[i];
      const auto [t0, t1] = set.neighbours[i];
      EXPECT_TRUE(ref.hits_triangle(r, t0) || ref.hits_triangle(r, t1))
          << "ray " << i << " misses both triangles of its edge: " << rays::hex(r);
      EXPECT_LE(line_distance(r, set.targets[i]), tol) << "ray " << i << " misses its target";
      expect_on_edge(mesh, set, i);
    }
  }
}

TEST(RaySets, AimedEdgeAndVertexRaysPassThroughTheirTargets) {
  for (const TriangleMesh& mesh : test_meshes()) {
    const auto edges = rays::shared_edges(mesh);
    const double tol = rounding(magnitude(mesh));
    for (const rays::RaySet& set :
         {rays::edge_rays(mesh, edges, 3000, 31), rays::vertex_rays(mesh, 3000, 32)}) {
      ASSERT_EQ(set.rays.size(), 3000u);
      ASSERT_EQ(set.targets.size(), set.rays.size());
      std::size_t exact = 0;
      for (std::size_t i = 0; i < set.rays.size(); ++i) {
        const bool through = exactly_through(set.rays[i], set.targets[i]);
        exact += through ? 1 : 0;
        if (!through) {
          EXPECT_LE(line_distance(set.rays[i], set.targets[i]), tol)
              << "ray " << i << " misses its target";
        }
        if (set.kind == rays::RayKind::edge) {
          expect_on_edge(mesh, set, i);
        } else {
          EXPECT_EQ(set.targets[i], Vec3d(mesh.positions[set.target_vertex[i]]))
              << "ray " << i << " is not aimed at its vertex";
        }
      }
      EXPECT_EQ(exact, set.exact_through) << rays::ray_kind_name(set.kind);
      EXPECT_GT(exact, set.rays.size() / 4) << rays::ray_kind_name(set.kind);
    }
  }
}

TEST(RaySets, StrokeRaysShareOneEyePerStroke) {
  const TriangleMesh mesh = test_meshes()[0];
  const rays::RaySet set = rays::stroke_rays(mesh, 3500, 41);
  ASSERT_EQ(set.strokes.size(), 4u);
  ASSERT_EQ(set.rays.size(), 4 * rays::kStrokeSamples);
  for (std::size_t s = 0; s < set.strokes.size(); ++s) {
    const rays::ScreenStroke& stroke = set.strokes[s];
    const Vec3f eye(stroke.camera.position);
    if (s > 0) {
      EXPECT_NE(eye, Vec3f(set.strokes[s - 1].camera.position));
    }
    ASSERT_EQ(stroke.points.size(), rays::kStrokeSamples);
    for (std::size_t i = 0; i < rays::kStrokeSamples; ++i) {
      const Ray& r = set.rays[s * rays::kStrokeSamples + i];
      EXPECT_EQ(r.origin, eye) << "stroke " << s << " ray " << i;
      const Ray expected = stroke.camera.ray(stroke.points[i][0], stroke.points[i][1]).to_float();
      EXPECT_EQ(r.direction, expected.direction) << "stroke " << s << " ray " << i;
    }
  }
}

bool same_rays(const rays::RaySet& a, const rays::RaySet& b) {
  return a.rays.size() == b.rays.size() &&
         std::memcmp(a.rays.data(), b.rays.data(), a.rays.size() * sizeof(Ray)) == 0;
}

TEST(RaySets, SameSeedSameRaysOtherSeedOtherRays) {
  const TriangleMesh mesh = test_meshes()[0];
  const auto edges = rays::shared_edges(mesh);
  const auto make = [&](rays::RayKind kind, std::uint64_t seed) {
    return kind == rays::RayKind::edge ? rays::edge_rays(mesh, edges, 2000, seed)
                                       : rays::make_ray_set(kind, mesh, 2000, seed);
  };
  for (rays::RayKind kind : {rays::RayKind::stroke, rays::RayKind::mixed, rays::RayKind::random,
                             rays::RayKind::edge, rays::RayKind::vertex}) {
    SCOPED_TRACE(rays::ray_kind_name(kind));
    const rays::RaySet a = make(kind, 5), b = make(kind, 5), c = make(kind, 6);
    EXPECT_EQ(a.kind, kind);
    ASSERT_FALSE(a.rays.empty());
    EXPECT_TRUE(same_rays(a, b));
    EXPECT_FALSE(same_rays(a, c));
  }
  EXPECT_TRUE(same_rays(rays::facing_edge_rays(mesh, 2000), rays::facing_edge_rays(mesh, 2000)));
  EXPECT_FALSE(
      same_rays(rays::facing_edge_rays(mesh, 2000), rays::facing_edge_rays(mesh, 2000, 78)));
}

}  // namespace
}  // namespace sketch::validation
