// SPDX-License-Identifier: BSD-3-Clause
// combine_regions: several regions of one mesh in one cut mesh, each face labelled with the
// innermost region holding it; curves that share a triangle are refused.
#include "sketch/annotations/region_set.h"

#include "region_test_support.h"

namespace sketch {
namespace {

using namespace region_testing;

double perimeter_of(const std::vector<Vec2>& p) {
  double sum = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
    sum += std::hypot(p[(i + 1) % p.size()][0] - p[i][0], p[(i + 1) % p.size()][1] - p[i][1]);
  return sum;
}

// An outer region, a hole-like region inside it, and one apart from both (corners off the
// grid lines, so every curve splits the triangles it crosses).
const std::vector<Vec2> kOuter{{0.103, 0.117}, {0.537, 0.129}, {0.548, 0.883}, {0.111, 0.871}};
const std::vector<Vec2> kInner{{0.213, 0.307}, {0.409, 0.291}, {0.397, 0.513}, {0.229, 0.489}};
const std::vector<Vec2> kApart{{0.667, 0.211}, {0.893, 0.229}, {0.871, 0.613}, {0.689, 0.597}};

TEST(RegionSet, NestedAndSeparateRegionsInOneCutMesh) {
  const int n = 32;
  auto scene = scene_of(testing::grid(n));
  const TriangleMesh& mesh = scene->mesh(0);
  const Region outer = cut_region(*scene, polygon_path(mesh, n, kOuter));
  const Region inner = cut_region(*scene, polygon_path(mesh, n, kInner));
  const Region apart = cut_region(*scene, polygon_path(mesh, n, kApart));
  // Either order: the innermost region labels its faces, whichever comes first.
  const std::vector<LabelledRegion> orders[] = {{{7, &outer}, {3, &inner}, {12, &apart}},
                                                {{3, &inner}, {12, &apart}, {7, &outer}}};
  for (const std::vector<LabelledRegion>& regions : orders) {
    const RegionSetCut set = combine_regions(*scene, regions);
    ASSERT_EQ(set.region.size(), set.cut.triangles.size());

    std::map<int, double> area;
    for (std::size_t f = 0; f < set.cut.triangles.size(); ++f) {
      const auto& t = set.cut.triangles[f];
      area[set.region[f]] +=
          triangle_area(set.cut.points[t[0]], set.cut.points[t[1]], set.cut.points[t[2]]);
      EXPECT_EQ(set.cut.inside[f], set.region[f] != 0 ? 1 : 0);
    }
    const double a_outer = polygon_area(kOuter), a_inner = polygon_area(kInner),
                 a_apart = polygon_area(kApart);
    EXPECT_EQ(area.size(), 4u);
    EXPECT_NEAR(area[3], a_inner, 1e-9 * a_inner);  // the inner region keeps its own id
    EXPECT_NEAR(area[7], a_outer - a_inner, 1e-9 * a_outer);
    EXPECT_NEAR(area[12], a_apart, 1e-9 * a_apart);
    EXPECT_NEAR(area[0], 1 - a_outer - a_apart, 1e-9);
    EXPECT_NEAR(area[0] + area[3] + area[7] + area[12], 1.0, 1e-12);

    // A valid cut mesh: pieces sum to their triangles, no T-junction, no duplicate; the border
    // between any region and the outside is the outer and the separate curves.
    Region any;
    any.surface = 0;
    any.area = a_outer + a_apart;
    any.perimeter = perimeter_of(kOuter) + perimeter_of(kApart);
    any.cut = set.cut;
    expect_valid_cut(*scene, any);
    // Every point is one the regions' own cuts had: nothing computed again.
    std::set<std::array<double, 3>> own;
    for (const Region* r : {&outer, &inner, &apart})
      for (const Vec3d& p : r->cut.points)
        own.insert({p.x, p.y, p.z});
    for (const Vec3d& p : set.cut.points)
      EXPECT_TRUE(own.count({p.x, p.y, p.z}));
    EXPECT_EQ(set.cut.points.size(), own.size());
  }
}

TEST(RegionSet, CurvesThatShareATriangleAreRefused) {
  const int n = 32;
  auto scene = scene_of(testing::grid(n));
  const TriangleMesh& mesh = scene->mesh(0);
  const Region outer = cut_region(*scene, polygon_path(mesh, n, kOuter));
  std::vector<Vec2> across = kApart;
  for (Vec2& p : across)
    p[0] -= 0.3;  // now over the outer curve's right side
  const Region crossing = cut_region(*scene, polygon_path(mesh, n, across));
  const LabelledRegion regions[] = {{7, &outer}, {9, &crossing}};
  try {
    (void)combine_regions(*scene, regions);
    ADD_FAILURE() << "accepted";
  } catch (const RegionError& e) {
    EXPECT_NE(std::string(e.what()).find("annotations 7 and 9 both cut triangle"),
              std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("one at a time (--id)"), std::string::npos);
  }
  // One region alone is its own cut, labelled with its id.
  const LabelledRegion one[] = {{7, &outer}};
  const RegionSetCut alone = combine_regions(*scene, one);
  EXPECT_EQ(alone.cut.triangles, outer.cut.triangles);
  EXPECT_EQ(alone.cut.points, outer.cut.points);
  for (std::size_t f = 0; f < alone.region.size(); ++f)
    EXPECT_EQ(alone.region[f], outer.cut.inside[f] ? 7 : 0);
  EXPECT_TRUE(combine_regions(*scene, {}).cut.triangles.empty());
}

}  // namespace
}  // namespace sketch
