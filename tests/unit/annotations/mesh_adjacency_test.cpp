// SPDX-License-Identifier: BSD-3-Clause
#include "sketch/mesh/mesh_adjacency.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <thread>
#include <utility>
#include <vector>

#include "../test_meshes.h"
#include "sketch/strokes/scene.h"

namespace sketch {
namespace {

constexpr std::uint32_t kNo = MeshAdjacency::kNoTriangle;

using EdgeKey = std::pair<std::uint32_t, std::uint32_t>;

EdgeKey edge_key(const TriangleMesh& m, std::size_t k, int e) {
  const std::uint32_t a = m.triangles[k][e], b = m.triangles[k][(e + 1) % 3];
  return {std::min(a, b), std::max(a, b)};
}

bool usable(const TriangleMesh& m, std::size_t k) {
  for (std::uint32_t v : m.triangles[k])
    if (v >= m.positions.size()) return false;
  return triangle_usable(m, k);
}

/// Brute force: every (triangle, edge) of the usable triangles, by mesh edge.
std::map<EdgeKey, std::vector<std::pair<std::size_t, int>>> edge_uses(const TriangleMesh& m) {
  std::map<EdgeKey, std::vector<std::pair<std::size_t, int>>> uses;
  for (std::size_t k = 0; k < m.triangle_count(); ++k) {
    if (!usable(m, k)) continue;
    for (int e = 0; e < 3; ++e)
      uses[edge_key(m, k, e)].push_back({k, e});
  }
  return uses;
}

/// Checks the adjacency against the brute force: exactly two uses give each other as
/// neighbours (and neighbour_edge names the same mesh edge), everything else kNoTriangle.
/// Returns the number of (triangle, edge) pairs with a neighbour.
std::size_t check_against_brute_force(const TriangleMesh& m, const MeshAdjacency& adj) {
  EXPECT_EQ(adj.triangle_count(), m.triangle_count());
  const auto uses = edge_uses(m);
  std::size_t linked = 0;
  for (std::size_t k = 0; k < m.triangle_count(); ++k)
    for (int e = 0; e < 3; ++e) {
      const std::uint32_t n = adj.neighbour(k, e);
      if (!usable(m, k)) {
        EXPECT_EQ(n, kNo) << "unusable triangle " << k;
        continue;
      }
      const auto& u = uses.at(edge_key(m, k, e));
      if (u.size() != 2) {
        EXPECT_EQ(n, kNo) << "triangle " << k << " edge " << e << " has " << u.size() << " uses";
        EXPECT_EQ(adj.neighbour_edge(k, e), -1);
        continue;
      }
      const auto other = u[0].first == k ? u[1] : u[0];
      EXPECT_EQ(n, other.first) << "triangle " << k << " edge " << e;
      EXPECT_EQ(adj.neighbour_edge(k, e), other.second) << "triangle " << k << " edge " << e;
      if (n != kNo) {
        const int back = adj.neighbour_edge(k, e);
        EXPECT_EQ(adj.neighbour(n, back), k);
        EXPECT_EQ(adj.neighbour_edge(n, back), e);
        EXPECT_EQ(edge_key(m, n, back), edge_key(m, k, e));
        ++linked;
      }
    }
  return linked;
}

TEST(AdjacencyTest, GridInteriorEdgesHaveTheirNeighbour) {
  const int n = 5;
  const TriangleMesh m = testing::grid(n);
  const MeshAdjacency adj(m);
  // A grid of n x n quads has 3 n^2 + 2 n edges, 4 n of them on the border.
  const std::size_t interior = 3 * n * n + 2 * n - 4 * n;
  EXPECT_EQ(check_against_brute_force(m, adj), 2 * interior);

  // Explicitly: quad (i, j) is triangles 2 q (lower, corners (i,j) (i+1,j) (i+1,j+1)) and
  // 2 q + 1 (upper, (i,j) (i+1,j+1) (i,j+1)); they share the diagonal: edge 2 of the lower,
  // edge 0 of the upper.
  const auto quad = [&](int i, int j) { return static_cast<std::size_t>(2 * (j * n + i)); };
  EXPECT_EQ(adj.neighbour(quad(2, 2), 2), quad(2, 2) + 1);
  EXPECT_EQ(adj.neighbour_edge(quad(2, 2), 2), 0);
  // The lower triangle's edge 1 ((i+1,j) -> (i+1,j+1)) borders the upper of the quad right.
  EXPECT_EQ(adj.neighbour(quad(2, 2), 1), quad(3, 2) + 1);
  EXPECT_EQ(adj.neighbour_edge(quad(2, 2), 1), 2);
  // Its edge 0 ((i,j) -> (i+1,j)) borders the upper triangle of the quad below.
  EXPECT_EQ(adj.neighbour(quad(2, 2), 0), quad(2, 1) + 1);
  EXPECT_EQ(adj.neighbour_edge(quad(2, 2), 0), 1);
  // The border: the bottom row's lower triangles have no neighbour below.
  EXPECT_EQ(adj.neighbour(quad(2, 0), 0), kNo);
  EXPECT_EQ(adj.neighbour_edge(quad(2, 0), 0), -1);
  EXPECT_EQ(adj.neighbour(quad(n - 1, 1), 1), kNo);
}

TEST(AdjacencyTest, ClosedSphereHasNoBorder) {
  const TriangleMesh m = testing::uv_sphere(12, 20);
  const MeshAdjacency adj(m);
  EXPECT_EQ(check_against_brute_force(m, adj), 3 * m.triangle_count());
}

TEST(AdjacencyTest, NonManifoldEdgeHasNoNeighbours) {
  // Three triangles on the edge 0-1 (a book of three pages), a fourth beside the first.
  TriangleMesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {0.5f, 1, 0}, {0.5f, -1, 0}, {0.5f, 0, 1}, {1, 1, 0}};
  m.triangles = {{0, 1, 2}, {1, 0, 3}, {0, 1, 4}, {1, 5, 2}};
  const MeshAdjacency adj(m);
  for (std::size_t k = 0; k < 3; ++k)
    EXPECT_EQ(adj.neighbour(k, 0), kNo) << "page " << k;
  // Edge 1-2 of the first is an ordinary edge shared with the fourth.
  EXPECT_EQ(adj.neighbour(0, 1), 3u);
  EXPECT_EQ(adj.neighbour(3, 2), 0u);
  EXPECT_EQ(check_against_brute_force(m, adj), 2u);
  // The pages know each other: from each, the other two, by the edge that is 0-1 in them.
  for (std::uint32_t k = 0; k < 3; ++k) {
    std::vector<std::uint32_t> others;
    adj.others_on_edge(m, k, 0, others);
    std::sort(others.begin(), others.end());
    std::vector<std::uint32_t> expected;
    for (std::uint32_t j = 0; j < 3; ++j)
      if (j != k) expected.push_back(3 * j);  // edge 0 of each page is 0-1
    EXPECT_EQ(others, expected) << "page " << k;
  }
  // An ordinary edge and a border edge have none.
  std::vector<std::uint32_t> none;
  adj.others_on_edge(m, 0, 1, none);
  adj.others_on_edge(m, 3, 0, none);
  EXPECT_TRUE(none.empty());
}

TEST(AdjacencyTest, UnusableTrianglesHaveNoNeighbours) {
  TriangleMesh m = testing::grid(3);
  m.triangles[4] = {2, 2, 7};                                    // a repeated vertex
  m.positions[15][0] = std::numeric_limits<float>::quiet_NaN();  // top-right: triangles 16, 17
  m.triangles.push_back({0, 1, 999});                            // an index out of range
  const MeshAdjacency adj(m);
  for (std::size_t k : {4, 16, 17, 18})
    for (int e = 0; e < 3; ++e)
      EXPECT_EQ(adj.neighbour(k, e), kNo) << "triangle " << k;
  // Where triangle 4 was, its neighbours see a border.
  EXPECT_EQ(adj.neighbour(5, 0), kNo);
  EXPECT_EQ(adj.neighbour(14, 1), kNo);  // left of 17
  EXPECT_EQ(adj.neighbour(13, 1), kNo);  // below 16
  // 21 interior edges; 4 shared one, 16 and 17 three.
  EXPECT_EQ(check_against_brute_force(m, adj), 2u * (21 - 1 - 3));
}

TEST(AdjacencyTest, WindingDoesNotMatter) {
  TriangleMesh m = testing::grid(2);
  std::swap(m.triangles[3][0], m.triangles[3][1]);  // flipped
  const MeshAdjacency adj(m);
  EXPECT_EQ(check_against_brute_force(m, adj), 2u * (3 * 4 + 4 - 8));
}

TEST(AdjacencyTest, HighValenceVertex) {
  // A fan of 100 triangles around vertex 0, closed: its bucket is sorted, not scanned.
  TriangleMesh m;
  m.positions.push_back({0, 0, 0});
  const int n = 100;
  for (int i = 0; i < n; ++i) {
    const double a = 2 * 3.141592653589793 * i / n;
    m.positions.push_back({static_cast<float>(std::cos(a)), static_cast<float>(std::sin(a)), 0});
  }
  for (int i = 0; i < n; ++i)
    m.triangles.push_back(
        {0, static_cast<std::uint32_t>(1 + i), static_cast<std::uint32_t>(1 + (i + 1) % n)});
  const MeshAdjacency adj(m);
  EXPECT_EQ(check_against_brute_force(m, adj), 2u * n);
  EXPECT_EQ(adj.neighbour(0, 0), static_cast<std::uint32_t>(n - 1));
  EXPECT_EQ(adj.neighbour(0, 2), 1u);
}

struct CancelAfter : CancelToken {
  explicit CancelAfter(int polls) : left(polls) {}
  bool requested() const override { return --left < 0; }
  mutable int left;
};

TEST(AdjacencyTest, Cancels) {
  const TriangleMesh m = testing::grid(200);  // 80000 triangles: polled after 65536
  CancelAfter now(0);
  EXPECT_THROW(MeshAdjacency(m, &now), Cancelled);
  CancelAfter later(1);
  EXPECT_THROW(MeshAdjacency(m, &later), Cancelled);
  CancelAfter never(1000);
  EXPECT_NO_THROW(MeshAdjacency(m, &never));
}

TEST(AdjacencyTest, MillionTriangles) {
  const int n = 708;  // 1,002,528 triangles
  const TriangleMesh m = testing::grid(n);
  const auto start = std::chrono::steady_clock::now();
  const MeshAdjacency adj(m);
  const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  std::printf("MeshAdjacency of %zu triangles: %.1f ms\n", m.triangle_count(), ms);
  RecordProperty("build_ms", std::to_string(ms));
  std::size_t border = 0;
  for (std::size_t k = 0; k < adj.triangle_count(); ++k)
    for (int e = 0; e < 3; ++e) {
      const std::uint32_t nb = adj.neighbour(k, e);
      if (nb == kNo) {
        ++border;
        continue;
      }
      ASSERT_EQ(adj.neighbour(nb, adj.neighbour_edge(k, e)), k);
    }
  EXPECT_EQ(border, 4u * n);
}

TEST(AdjacencyTest, SceneBuildsItOnceAndShares) {
  Scene scene;
  const int plane = scene.add_plane(DrawingPlane{});
  const int mesh = scene.add_mesh(std::make_shared<TriangleMesh>(testing::grid(4)));
  EXPECT_THROW((void)scene.adjacency(plane), std::invalid_argument);
  EXPECT_THROW((void)scene.adjacency(7), std::out_of_range);

  std::vector<const MeshAdjacency*> seen(4);
  std::vector<std::thread> threads;
  for (std::size_t i = 0; i < seen.size(); ++i)
    threads.emplace_back([&, i] { seen[i] = &scene.adjacency(mesh); });
  for (auto& t : threads)
    t.join();
  for (const MeshAdjacency* a : seen)
    EXPECT_EQ(a, seen[0]);
  EXPECT_EQ(seen[0]->triangle_count(), 32u);
  EXPECT_EQ(seen[0]->neighbour(0, 2), 1u);

  const Scene copy = scene;
  EXPECT_EQ(&copy.adjacency(mesh), seen[0]);
  scene.set_transform(mesh, AffineTransform::translation({1, 2, 3}));
  EXPECT_EQ(&scene.adjacency(mesh), seen[0]);
}

}  // namespace
}  // namespace sketch
