// SPDX-License-Identifier: BSD-3-Clause
// The 8-wide BVH, its packet traversal and the stroke caster against the binary tree and brute
// force: the same closest hit (t and triangle), on random, edge-aimed and stroke-like rays.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <initializer_list>
#include <map>
#include <optional>
#include <random>
#include <span>
#include <utility>
#include <vector>

#include "sketch/bvh/bvh.h"
#include "sketch/bvh/mesh_bvh.h"
#include "sketch/bvh/stroke_caster.h"
#include "sketch/bvh/wide_bvh.h"
#include "sketch/geometry/triangle.h"
#include "test_meshes.h"

namespace sketch {
namespace {

using testing::grid;
using testing::triangle_soup;
using testing::uv_sphere;

/// Closest hit through the binary tree's own traversal (bvh.h), with the same tie rule.
std::optional<MeshHit> binary_closest(const MeshBvh& mb, const Ray& ray) {
  const Bvh& bvh = mb.bvh();
  const TriangleMesh& mesh = mb.mesh();
  const WatertightRay wr(ray);
  std::optional<MeshHit> best;
  traverse_closest(bvh, ray, [&](std::uint32_t first, std::uint32_t count, float t_max) {
    for (std::uint32_t i = first; i < first + count; ++i) {
      const std::uint32_t k = bvh.primitive_indices[i];
      const auto& t = mesh.triangles[k];
      TriangleHit h;
      if (intersect_watertight(wr, mesh.positions[t[0]], mesh.positions[t[1]], mesh.positions[t[2]],
                               ray.t_min, ray.t_max, h) &&
          (!best || h.t < best->t || (h.t == best->t && k < best->triangle)))
        best = MeshHit{h.t, k, h.b1, h.b2};
    }
    // Prune a little beyond the best, so ties are never pruned away.
    return best ? std::min(ray.t_max, best->t * (1 + 1e-4f)) : t_max;
  });
  return best;
}

void expect_same(const std::optional<MeshHit>& a, const std::optional<MeshHit>& b, int i) {
  ASSERT_EQ(a.has_value(), b.has_value()) << "ray " << i;
  if (!a) return;
  EXPECT_EQ(a->t, b->t) << "ray " << i;
  EXPECT_EQ(a->triangle, b->triangle) << "ray " << i;
  EXPECT_EQ(a->b1, b->b1) << "ray " << i;
  EXPECT_EQ(a->b2, b->b2) << "ray " << i;
}

std::vector<Ray> random_rays(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(-1.5f, 1.5f);
  std::normal_distribution<float> g(0, 1);
  std::vector<Ray> rays;
  for (int i = 0; i < n; ++i)
    rays.push_back({{u(rng), u(rng), u(rng)}, {g(rng), g(rng), g(rng)}});
  return rays;
}

/// A ray from an eye at a point of an edge shared by two triangles, or at one of the edge's
/// vertices, and what it aims at.
struct AimedRay {
  Ray ray;
  Vec3f target;
  std::uint32_t a, b;                      ///< the edge's vertices (a is the vertex aimed at)
  std::array<std::uint32_t, 2> triangles;  ///< the two triangles that share the edge
  bool at_vertex;
};

/// Rays from `eye` at edges of `mesh` shared by exactly two triangles that both face the eye
/// (at more than 6 degrees), so that the edge is no silhouette and nothing of the mesh hides it:
/// each ray meets both neighbours at its target, or one of them within rounding of it (ties
/// between neighbours). Every fourth ray aims at a vertex all of whose edges are such edges.
std::vector<AimedRay> edge_rays(const TriangleMesh& mesh, const Vec3f& eye, int n, unsigned seed) {
  using Edge = std::pair<std::uint32_t, std::uint32_t>;
  std::map<Edge, std::vector<std::uint32_t>> sharing;
  for (std::uint32_t k = 0; k < mesh.triangle_count(); ++k)
    for (int e = 0; e < 3; ++e) {
      const std::uint32_t a = mesh.triangles[k][e], b = mesh.triangles[k][(e + 1) % 3];
      sharing[{std::min(a, b), std::max(a, b)}].push_back(k);
    }
  const auto faces_eye = [&](std::uint32_t k) {
    const auto& t = mesh.triangles[k];
    const Vec3d p0(mesh.positions[t[0]]), p1(mesh.positions[t[1]]), p2(mesh.positions[t[2]]);
    return dot(normalize(cross(p1 - p0, p2 - p0)), normalize(Vec3d(eye) - p0)) > 0.1;
  };
  std::vector<std::pair<Edge, std::array<std::uint32_t, 2>>> edges;
  std::vector<int> good_edges(mesh.positions.size(), 0), all_edges(mesh.positions.size(), 0);
  for (const auto& [edge, tris] : sharing) {
    const bool good = tris.size() == 2 && faces_eye(tris[0]) && faces_eye(tris[1]);
    for (const std::uint32_t v : {edge.first, edge.second}) {
      ++all_edges[v];
      good_edges[v] += good;
    }
    if (good) edges.push_back({edge, {tris[0], tris[1]}});
  }
  std::vector<AimedRay> rays;
  if (edges.empty()) return rays;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(0.05f, 0.95f);
  while (static_cast<int>(rays.size()) < n) {
    const auto& [edge, tris] = edges[rng() % edges.size()];
    const bool swap = rng() % 2 == 1;
    const std::uint32_t a = swap ? edge.second : edge.first, b = swap ? edge.first : edge.second;
    const bool at_vertex = rays.size() % 4 == 0;
    if (at_vertex && good_edges[a] != all_edges[a]) continue;
    const Vec3f pa = mesh.positions[a], pb = mesh.positions[b];
    const Vec3f target = at_vertex ? pa : pa + (pb - pa) * u(rng);
    rays.push_back({{eye, target - eye}, target, a, b, tris, at_vertex});
  }
  return rays;
}

std::vector<Ray> just_rays(const std::vector<AimedRay>& aimed) {
  std::vector<Ray> out;
  for (const AimedRay& r : aimed)
    out.push_back(r.ray);
  return out;
}

/// The aimed rays really meet the mesh at their targets: brute force finds the closest hit there
/// (within float rounding of the target), on a triangle that contains the aimed edge (or vertex).
/// A miss is a leak through a shared edge or vertex. Returns how many rays meet both neighbours.
int expect_on_their_targets(const TriangleMesh& mesh, const std::vector<AimedRay>& rays) {
  int both = 0;
  for (std::size_t i = 0; i < rays.size(); ++i) {
    const AimedRay& r = rays[i];
    const auto hit = closest_hit_brute_force(mesh, r.ray);
    EXPECT_TRUE(hit) << "aimed ray " << i << " leaks";
    if (!hit) continue;
    const Vec3f p = r.ray.origin + r.ray.direction * hit->t;
    EXPECT_LT(length(Vec3d(p) - Vec3d(r.target)), 1e-5) << "aimed ray " << i << " lands elsewhere";
    const auto& t = mesh.triangles[hit->triangle];
    const auto has = [&](std::uint32_t v) { return t[0] == v || t[1] == v || t[2] == v; };
    EXPECT_TRUE(has(r.a) && (r.at_vertex || has(r.b)))
        << "aimed ray " << i << " lands on triangle " << hit->triangle << ", not at its edge";
    const WatertightRay wr(r.ray);
    int met = 0;
    for (const std::uint32_t k : r.triangles) {
      const auto& n = mesh.triangles[k];
      TriangleHit h;
      met += intersect_watertight(wr, mesh.positions[n[0]], mesh.positions[n[1]],
                                  mesh.positions[n[2]], r.ray.t_min, r.ray.t_max, h);
    }
    both += met == 2;
  }
  return both;
}

TEST(WideBvh, CollapsedTreeHoldsEveryLeafOnce) {
  const TriangleMesh mesh = triangle_soup(5000, 11);
  const MeshBvh mb(mesh);
  const WideBvh& wide = mb.wide();
  ASSERT_FALSE(wide.empty());
  std::vector<int> seen(mb.bvh().primitive_indices.size(), 0);
  std::vector<std::uint32_t> stack{0};
  std::size_t visited = 0;
  while (!stack.empty()) {
    const WideNode& n = wide.nodes[stack.back()];
    stack.pop_back();
    ++visited;
    EXPECT_NE(n.valid, 0) << "no empty nodes";
    for (int s = 0; s < kWideArity; ++s) {
      if (!(n.valid >> s & 1)) continue;
      const std::uint32_t ref = n.child[s];
      if (wide_is_leaf(ref)) {
        for (std::uint32_t i = 0; i < wide_leaf_count(ref); ++i)
          ++seen[wide_leaf_first(ref) + i];
      } else {
        stack.push_back(ref);
      }
    }
  }
  EXPECT_EQ(visited, wide.nodes.size());
  for (int c : seen)
    EXPECT_EQ(c, 1);
}

/// Every vertex of every triangle under `ref`, for the containment test below.
void gather_points(const WideBvh& wide, const decltype(Bvh::primitive_indices)& ids,
                   const TriangleMesh& mesh, std::uint32_t ref, std::vector<Vec3f>& out) {
  if (wide_is_leaf(ref)) {
    for (std::uint32_t i = 0; i < wide_leaf_count(ref); ++i)
      for (std::uint32_t v : mesh.triangles[ids[wide_leaf_first(ref) + i]])
        out.push_back(mesh.positions[v]);
    return;
  }
  const WideNode& n = wide.nodes[ref];
  for (int s = 0; s < kWideArity; ++s)
    if (n.valid >> s & 1) gather_points(wide, ids, mesh, n.child[s], out);
}

TEST(WideBvh, QuantizedBoxesContainEveryTriangleBelowThem) {
  // Meshes far from the origin and of very different extents per axis stress the rounding of
  // the 8-bit grids: each decoded box must still hold every vertex under it, exactly.
  TriangleMesh far = triangle_soup(3000, 5);
  for (auto& p : far.positions)
    p = Vec3f{p.x * 1e-3f + 12345.678f, p.y * 40.0f - 9.5e3f, p.z * 1e-6f + 0.1f};
  const TriangleMesh sphere = uv_sphere(40, 80, 3.0f);
  for (const TriangleMesh* mesh : {static_cast<const TriangleMesh*>(&far), &sphere}) {
    const MeshBvh mb(*mesh);
    const WideBvh& wide = mb.wide();
    const auto& ids = mb.bvh().primitive_indices;
    std::size_t checked = 0;
    for (const WideNode& n : wide.nodes)
      for (int s = 0; s < kWideArity; ++s) {
        if (!(n.valid >> s & 1)) continue;
        const BBox box = n.child_box(s);
        std::vector<Vec3f> points;
        gather_points(wide, ids, *mesh, n.child[s], points);
        for (const Vec3f& p : points) {
          for (int a = 0; a < 3; ++a) {
            ASSERT_LE(box.lower[a], p[a]) << "axis " << a;
            ASSERT_GE(box.upper[a], p[a]) << "axis " << a;
          }
          ++checked;
        }
      }
    EXPECT_GT(checked, 9000u);
  }
}

TEST(WideBvh, WideEqualsBinaryEqualsBruteForceOnRandomRays) {
  const TriangleMesh mesh = triangle_soup(3000, 5);
  for (const BvhBuilder builder : {BvhBuilder::sah, BvhBuilder::median}) {
    MeshBvh::Options options;
    options.builder = builder;
    const MeshBvh mb(mesh, options);
    const auto rays = random_rays(3000, 17);
    for (int i = 0; i < static_cast<int>(rays.size()); ++i) {
      const auto brute = closest_hit_brute_force(mesh, rays[i]);
      expect_same(mb.closest_hit(rays[i]), brute, i);
      expect_same(binary_closest(mb, rays[i]), brute, i);
      EXPECT_EQ(mb.any_hit(rays[i]), brute.has_value()) << i;
    }
  }
}

TEST(WideBvh, EdgeAimedRaysNeverLeakAndTieTheSameWay) {
  const TriangleMesh g = grid(40);
  const MeshBvh mb(g);
  const auto aimed = edge_rays(g, {0.3f, 0.6f, 1.5f}, 20000, 3);
  // Every ray meets the grid at its target on a neighbour of its edge, and a good share meets
  // both neighbours there: those are the ties the lowest id must win.
  const int both = expect_on_their_targets(g, aimed);
  EXPECT_GT(both, 10000) << "rays meeting both neighbours of their edge";
  const auto rays = just_rays(aimed);
  for (int i = 0; i < static_cast<int>(rays.size()); ++i) {
    const auto brute = closest_hit_brute_force(g, rays[i]);
    expect_same(mb.closest_hit(rays[i]), brute, i);
    expect_same(binary_closest(mb, rays[i]), brute, i);
  }
}

TEST(WideBvh, SameTreeAtAnyThreadCount) {
  const TriangleMesh mesh = uv_sphere(200, 400);  // big enough for parallel subtrees
  MeshBvh::Options one, many;
  one.build_threads = 1;
  many.build_threads = 0;
  one.keep_binary_tree = many.keep_binary_tree = true;
  const MeshBvh a(mesh, one), b(mesh, many);
  ASSERT_EQ(a.bvh().nodes.size(), b.bvh().nodes.size());
  for (std::size_t i = 0; i < a.bvh().nodes.size(); ++i) {
    EXPECT_EQ(a.bvh().nodes[i].first, b.bvh().nodes[i].first);
    EXPECT_EQ(a.bvh().nodes[i].count, b.bvh().nodes[i].count);
  }
  EXPECT_EQ(a.bvh().primitive_indices, b.bvh().primitive_indices);
  // The binary tree rebuilt on demand is the same tree.
  MeshBvh::Options lazy;
  const MeshBvh c(mesh, lazy);
  EXPECT_EQ(c.bvh().primitive_indices, a.bvh().primitive_indices);
}

TEST(StrokeCaster, EqualsPlainClosestHitAsDoesTheStream) {
  const TriangleMesh sphere = uv_sphere(96, 192, 1.0f);
  const TriangleMesh g = grid(48);
  for (const TriangleMesh* mesh : {&sphere, &g}) {
    const MeshBvh mb(*mesh);
    // A stroke: one eye, directions along a smooth curve, plus samples from the same eye aimed at
    // this mesh's shared edges and vertices mixed in.
    std::vector<Ray> rays;
    const Vec3f eye{0.2f, 0.4f, 2.5f};
    for (int i = 0; i < 3000; ++i) {
      const float s = i * 0.002f;
      const Vec3f target{0.5f * std::sin(3 * s) + 0.4f, 0.5f * std::cos(2 * s) + 0.5f, 0};
      rays.push_back({eye, target - eye});
    }
    const auto aimed = edge_rays(*mesh, eye, 2000, 9);
    EXPECT_GT(expect_on_their_targets(*mesh, aimed), 200) << "rays meeting both neighbours";
    for (const Ray& r : just_rays(aimed))
      rays.push_back(r);
    for (const Ray& r : random_rays(1000, 21))
      rays.push_back(r);  // no shared origin

    StrokeCaster one_by_one(mb);
    StrokeCaster caster(mb);
    std::vector<std::optional<MeshHit>> batch(rays.size()), streamed(rays.size());
    caster.cast(rays, batch);
    mb.closest_hits(rays, streamed);
    for (int i = 0; i < static_cast<int>(rays.size()); ++i) {
      const auto plain = mb.closest_hit(rays[i]);
      expect_same(one_by_one.cast(rays[i]), plain, i);
      expect_same(batch[i], plain, i);
      expect_same(streamed[i], plain, i);
    }
  }
}

using Batch = void (MeshBvh::*)(std::span<const Ray>, std::span<std::optional<MeshHit>>) const;

/// (mb.*batch) on the first n of `all` for each n: every ray is answered once, in its own place,
/// as closest_hit answers it, and nothing past the rays is written; on an empty mesh, all miss.
void expect_any_length_answered_in_place(const MeshBvh& mb, Batch batch,
                                         const std::vector<Ray>& all,
                                         std::initializer_list<std::size_t> lengths) {
  for (const std::size_t n : lengths) {
    const std::span<const Ray> rays(all.data(), n);
    std::vector<std::optional<MeshHit>> out(n + 1, MeshHit{-7.0f, 12345, 0, 0});
    (mb.*batch)(rays, out);
    for (std::size_t i = 0; i < n; ++i)
      expect_same(out[i], mb.closest_hit(rays[i]), static_cast<int>(i));
    ASSERT_TRUE(out[n].has_value());  // past the rays: untouched
    EXPECT_EQ(out[n]->triangle, 12345u);
  }
  const TriangleMesh empty;
  const MeshBvh none(empty);
  std::vector<std::optional<MeshHit>> out(20, MeshHit{1, 1, 0, 0});
  (none.*batch)(std::span<const Ray>(all.data(), std::min<std::size_t>(20, all.size())), out);
  for (std::size_t i = 0; i < std::min<std::size_t>(20, all.size()); ++i)
    EXPECT_FALSE(out[i].has_value()) << i;
}

TEST(MeshBvh, AnyHintGivesTheSameAnswer) {
  // A hint is only a place to start: stale, foreign, out of range or not a leaf at all, it
  // must never change the answer.
  const TriangleMesh sphere = uv_sphere(32, 64, 1.0f);
  const MeshBvh mb(sphere);
  const TriangleMesh other = triangle_soup(4000, 9);
  const MeshBvh foreign(other);
  std::vector<std::uint32_t> hints = {
      0, 1, 0xffffffffu, kWideLeaf, kWideLeaf | 0x07ffffffu, wide_leaf_ref(kWideMaxSlots - 1, 16)};
  std::mt19937 rng(12);
  for (int i = 0; i < 40; ++i)
    hints.push_back(static_cast<std::uint32_t>(rng()));
  for (const Ray& r : random_rays(200, 31)) {  // leaves of the other mesh's tree
    std::uint32_t h = 0;
    foreign.closest_hit(r, h);
    if (h) hints.push_back(h);
  }
  const std::vector<Ray> rays = random_rays(300, 13);
  for (int i = 0; i < static_cast<int>(rays.size()); ++i) {
    const auto plain = mb.closest_hit(rays[i]);
    for (const std::uint32_t hint : hints) {
      std::uint32_t h = hint;
      expect_same(mb.closest_hit(rays[i], h), plain, i);
      // On return the hint names this hit's leaf, or is 0 after a miss.
      EXPECT_EQ(h == 0, !plain.has_value()) << i;
      if (h != 0) EXPECT_TRUE(wide_is_leaf(h)) << i;
    }
  }
}

TEST(MeshBvh, StreamOfAnyLengthEqualsOneByOne) {
  // Fewer rays than the stream has slots, one more than a multiple, and so on.
  const TriangleMesh sphere = uv_sphere(24, 48, 1.0f);
  const MeshBvh mb(sphere);
  expect_any_length_answered_in_place(mb, &MeshBvh::closest_hits, random_rays(40, 5),
                                      {0, 1, 3, 7, 8, 9, 17, 40});
}

TEST(MeshBvh, PacketsEqualOneByOneWhateverTheRays) {
  const TriangleMesh sphere = uv_sphere(64, 128, 1.0f);
  const TriangleMesh soup = triangle_soup(3000, 5);
  const TriangleMesh g = grid(40);
  for (const TriangleMesh* mesh : {&sphere, &soup, &g}) {
    const MeshBvh mb(*mesh);
    std::mt19937 rng(3);
    std::normal_distribution<float> normal(0, 1);
    std::uniform_real_distribution<float> u(0, 1);
    std::vector<Ray> rays;
    // From a point inside the sphere in every direction, so that the direction signs change
    // from one ray to the next, with bounds of every kind side by side: some rays end before
    // the surface, some start beyond their nearest hit.
    const Vec3f inside{0.1f, -0.2f, 0.3f};
    for (int i = 0; i < 2000; ++i) {
      Ray r{inside, {normal(rng), normal(rng), normal(rng)}};
      if (i % 3 == 1) r.t_max = 0.5f + u(rng);
      if (i % 5 == 2) r.t_min = u(rng);
      rays.push_back(r);
    }
    // Runs of nearby directions from one eye, as a stroke, cut now and then by a ray from
    // elsewhere, and edge-aimed rays from another eye (ties between neighbours).
    const Vec3f eye{0.3f, 0.2f, 3.0f};
    const std::vector<Ray> others = random_rays(200, 8);
    for (int i = 0; i < 2000; ++i) {
      const float s = static_cast<float>(i) * 0.003f;
      const Vec3f target{0.6f * std::sin(5 * s) + 0.5f, 0.6f * std::cos(3 * s) + 0.5f, 0};
      rays.push_back({eye, target - eye});
      if (i % 11 == 0) rays.push_back(others[i / 11]);
    }
    if (mesh != &soup) {  // the soup shares no edges
      const auto aimed = edge_rays(*mesh, {0.3f, 0.6f, 1.5f}, 2000, 4);
      EXPECT_GT(expect_on_their_targets(*mesh, aimed), 200) << "rays meeting both neighbours";
      for (const Ray& r : just_rays(aimed))
        rays.push_back(r);
    }

    std::vector<std::optional<MeshHit>> out(rays.size());
    mb.closest_hits_coherent(rays, out);
    for (int i = 0; i < static_cast<int>(rays.size()); ++i) {
      const auto one = mb.closest_hit(rays[i]);
      expect_same(out[i], one, i);
      if (i % 7 == 0) expect_same(one, closest_hit_brute_force(*mesh, rays[i]), i);
    }
  }
}

TEST(MeshBvh, PacketsAndLoneRaysOnATreeTooBigToStayInCacheEqualOneByOne) {
  // On a tree this large, rays with no packet neighbour go through the stream instead of one at
  // a time: runs of stroke rays from one eye with random rays between them.
  const TriangleMesh soup = triangle_soup(200000, 9);
  const MeshBvh mb(soup);
  ASSERT_GE(mb.query_bytes(), MeshBvh::kStreamWorthBytes);
  std::vector<Ray> rays;
  const std::vector<Ray> others = random_rays(600, 12);
  const Vec3f eye{0.2f, -0.1f, 3.0f};
  for (int i = 0; i < 3000; ++i) {
    const float s = static_cast<float>(i) * 0.002f;
    rays.push_back(
        {eye, Vec3f{0.5f + 0.4f * std::sin(3 * s), 0.5f + 0.4f * std::cos(2 * s), 0.5f} - eye});
    if (i % 5 == 0) rays.push_back(others[i / 5]);
  }
  std::vector<std::optional<MeshHit>> out(rays.size());
  mb.closest_hits_coherent(rays, out);
  int hits = 0;
  for (int i = 0; i < static_cast<int>(rays.size()); ++i) {
    const auto one = mb.closest_hit(rays[i]);
    expect_same(out[i], one, i);
    hits += one.has_value();
    if (i % 50 == 0) expect_same(one, closest_hit_brute_force(soup, rays[i]), i);
  }
  EXPECT_GT(hits, 3000);  // the stroke rays meet the soup
}

TEST(MeshBvh, TiesAtTZeroGoToTheLowestIdInEveryMode) {
  // Rays that start on the mesh (t_min < 0), at the midpoint of a shared edge: both triangles
  // are hit at t = 0 exactly, and the lower id must win, whichever is found first. Each midpoint
  // sends three rays a fraction of a degree apart, so that closest_hits_coherent traces them as
  // one packet.
  const int n = 16;
  const TriangleMesh g = grid(n);
  MeshBvh::Options small_leaves;
  small_leaves.sah.max_leaf_size = 1;  // the two triangles of an edge in different leaves
  for (const MeshBvh::Options& options : {MeshBvh::Options{}, small_leaves}) {
    const MeshBvh mb(g, options);
    std::vector<Ray> rays;
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const float x = static_cast<float>(i) / n, y = static_cast<float>(j) / n;
        const float h = 0.5f / n;
        for (const Vec3f o :
             {Vec3f{x + h, y + h, 0}, Vec3f{x + 2 * h, y + h, 0}, Vec3f{x + h, y + 2 * h, 0}}) {
          if (o.x >= 1 || o.y >= 1) continue;  // on the border: one triangle only
          for (const Vec3f d :
               {Vec3f{0.1f, -0.2f, 1.0f}, Vec3f{0.11f, -0.2f, 1.0f}, Vec3f{0.1f, -0.21f, 1.0f}}) {
            Ray r{o, d};
            r.t_min = -1;
            rays.push_back(r);
          }
        }
      }
    std::vector<std::optional<MeshHit>> stream(rays.size()), packets(rays.size());
    mb.closest_hits(rays, stream);
    mb.closest_hits_coherent(rays, packets);
    for (int i = 0; i < static_cast<int>(rays.size()); ++i) {
      const auto truth = closest_hit_brute_force(g, rays[i]);
      ASSERT_TRUE(truth) << i;
      EXPECT_EQ(truth->t, 0.0f) << i;
      expect_same(mb.closest_hit(rays[i]), truth, i);
      expect_same(stream[i], truth, i);
      expect_same(packets[i], truth, i);
    }
  }
}

TEST(MeshBvh, PacketsOfAnyLengthEqualOneByOne) {
  // Fewer rays than one packet, one more than full packets in all lanes, and so on; the x
  // component of the direction changes sign at ray 440, which cuts a packet there.
  const TriangleMesh sphere = uv_sphere(24, 48, 1.0f);
  const MeshBvh mb(sphere);
  std::vector<Ray> all;
  const Vec3f eye{0.2f, 0.1f, 2.0f};
  for (int i = 0; i < 600; ++i)
    all.push_back({eye, Vec3f{0.0005f * static_cast<float>(i) - 0.02f, 0.2f, 0} - eye});
  expect_any_length_answered_in_place(mb, &MeshBvh::closest_hits_coherent, all,
                                      {0, 1, 2, 7, 8, 9, 31, 32, 33, 255, 256, 257, 600});
}

}  // namespace
}  // namespace sketch
