// SPDX-License-Identifier: GPL-3.0-or-later
// Snap-to-surface against CGAL: MeshBvh::closest_point and CGAL's AABB tree closest_point on
// CGAL's scans, for points spread over each scan's box and points just off its surface. The
// distances must agree to double rounding; the triangles too, except where the nearest point
// is on an edge or vertex that several triangles share (then the points must agree).
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Simple_cartesian.h>
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "sketch/bvh/mesh_bvh.h"
#include "sketch/mesh/off_file.h"

namespace sketch {
namespace {

using Kernel = CGAL::Simple_cartesian<double>;
using Triangle = Kernel::Triangle_3;
using Point = Kernel::Point_3;
using Primitive = CGAL::AABB_triangle_primitive<Kernel, std::vector<Triangle>::const_iterator>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, Primitive>>;

Point cgal_point(const Vec3d& v) {
  return {v.x, v.y, v.z};
}

class ClosestPointVsCgal : public ::testing::TestWithParam<std::string> {};

TEST_P(ClosestPointVsCgal, SameDistanceAndTriangle) {
  const TriangleMesh mesh =
      read_off_file(std::string(SKETCH_VALIDATION_MESH_DIR) + "/" + GetParam() + ".off");
  const MeshBvh bvh(mesh);
  // CGAL gets the same usable triangles, in the mesh's own frame, with their ids alongside.
  std::vector<Triangle> triangles;
  std::vector<std::uint32_t> ids;
  for (std::uint32_t k = 0; k < mesh.triangle_count(); ++k) {
    if (!triangle_usable(mesh, k)) continue;
    const auto& t = mesh.triangles[k];
    triangles.emplace_back(cgal_point(Vec3d(mesh.positions[t[0]])),
                           cgal_point(Vec3d(mesh.positions[t[1]])),
                           cgal_point(Vec3d(mesh.positions[t[2]])));
    ids.push_back(k);
  }
  Tree tree(triangles.begin(), triangles.end());
  tree.accelerate_distance_queries();

  const BBox box = mesh.bounds();
  const Vec3d lo(box.lower), d(box.diagonal());
  const double diagonal = length(d);
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> u(-0.2, 1.2), unit(0, 1);
  std::size_t same_triangle = 0, ties = 0, near_same = 0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    Vec3d p;
    if (i % 2 == 0) {
      p = lo + Vec3d{u(rng) * d.x, u(rng) * d.y, u(rng) * d.z};
    } else {
      // Just off the surface: a point of a random triangle moved along its normal.
      const auto& t =
          mesh.triangles[ids[static_cast<std::size_t>(unit(rng) * ids.size()) % ids.size()]];
      const Vec3d a(mesh.positions[t[0]]), b(mesh.positions[t[1]]), c(mesh.positions[t[2]]);
      double s = unit(rng), r = unit(rng);
      if (s + r > 1) s = 1 - s, r = 1 - r;
      p = a + (b - a) * s + (c - a) * r +
          normalize(cross(b - a, c - a)) * ((unit(rng) - 0.5) * 0.02 * diagonal);
    }
    const auto ours = bvh.closest_point(p);
    ASSERT_TRUE(ours) << i;
    const auto theirs = tree.closest_point_and_primitive(cgal_point(p));
    const Vec3d q{theirs.first.x(), theirs.first.y(), theirs.first.z()};
    const std::uint32_t their_id = ids[static_cast<std::size_t>(theirs.second - triangles.begin())];
    const double their_distance = length(q - p), our_distance = std::sqrt(ours->distance2);
    ASSERT_NEAR(our_distance, their_distance, 1e-12 * diagonal) << GetParam() << " point " << i;
    if (ours->triangle == their_id) {
      ++same_triangle;
      near_same += i % 2;
    } else {
      ++ties;
      EXPECT_LT(length(ours->point - q), 1e-9 * diagonal)
          << GetParam() << " point " << i << ": triangle " << ours->triangle << ", CGAL's "
          << their_id << " at another point";
    }
  }
  // Points far from the scan often snap to a vertex or an edge that several triangles share (a
  // tie); points just off the surface mostly land inside their triangle.
  std::printf(
      "%s: %zu of %d on the same triangle as CGAL (%zu of %d just off the surface), "
      "%zu at a shared edge or vertex\n",
      GetParam().c_str(), same_triangle, n, near_same, n / 2, ties);
  EXPECT_GT(near_same, n / 2 * 0.95) << ties << " ties";
}

INSTANTIATE_TEST_SUITE_P(Scans, ClosestPointVsCgal,
                         ::testing::Values("bunny00", "armadillo", "refined_elephant",
                                           "elephant-with-holes", "fold"),
                         [](const auto& info) {
                           std::string name = info.param;
                           for (char& ch : name)
                             if (ch == '-') ch = '_';
                           return name;
                         });

}  // namespace
}  // namespace sketch
