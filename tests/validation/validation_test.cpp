// SPDX-License-Identifier: GPL-3.0-or-later
// sketch's BVH closest hit against CGAL's AABB tree, every disagreement decided with exact
// predicates (see comparison.h for the rules), on CGAL's mesh collection and synthetic meshes.
// Each TEST prints its table to stdout, so `ctest -L validation -V` shows the figures.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include "comparison.h"
#include "exact_reference.h"
#include "ray_sets/ray_set.h"
#include "sketch/bvh/mesh_bvh.h"
#include "sketch/geometry/triangle.h"
#include "sketch/mesh/off_file.h"
#include "synthetic_meshes.h"

namespace sketch::validation {
namespace {

struct NamedMesh {
  std::string name;
  TriangleMesh mesh;
};

NamedMesh cgal_mesh(const std::string& name) {
  return {name, read_off_file(std::string(SKETCH_VALIDATION_MESH_DIR) + "/" + name + ".off")};
}

/// Rays of each kind cast per mesh and builder.
struct Budget {
  std::size_t random, stroke, edge, vertex;
};

const char* builder_name(BvhBuilder b) {
  return b == BvhBuilder::sah ? "sah" : "median";
}

void describe(const NamedMesh& m, const ExactReference& ref) {
  const MeshReport report = validate_mesh(m.mesh);
  std::printf("%s: %zu triangles, %zu usable, %zu shared edges%s%s\n", m.name.c_str(),
              m.mesh.triangle_count(), ref.usable_triangles(), rays::shared_edges(m.mesh).size(),
              report.warning().empty() ? "" : "; ", report.warning().c_str());
}

/// Disagreements with the exact answer among the aimed rays that only touch the surface at
/// their target (see crossing_at_target).
std::size_t touching_disagreements(const Figures& f) {
  return f.disagreements() - f.crossing_disagreements;
}

/// The bound on the grazing and t-junction buckets of aimed rays. A ray that crosses the surface
/// at its target is met there by every ray within rounding of it, so a watertight engine must
/// agree with the exact answer on all of them: none of those may graze. A ray that only touches
/// the surface (a silhouette, rim or fold seen edge-on) is decided by rounding: the watertight
/// test counts edges and vertices as inside, and the roundings of the sheared vertices tip a
/// touching ray either way with no preferred side, so a sound engine disagrees with the exact
/// answer on fewer than half of those (at most 23% here, on icosahedron vertices and tetrahedron
/// edges). An engine that leaves edges and vertices out, like Cramer's rule, disagrees on nearly
/// all of them (98% and more on the cube, see RulesCatchTheLeakyCramerEngine).
constexpr double kMaxTouchingDisagreement = 0.5;

/// Asserts the requirements on one row of figures. `skipped_triangles`: the mesh has degenerate
/// triangles that are left out (sketch never hits them).
void check(const Figures& f, bool skipped_triangles) {
  SCOPED_TRACE(f.mesh + " " + f.builder + " " + rays::ray_kind_name(f.kind));
  EXPECT_EQ(f.wrong_triangle, 0u) << "sketch reported a triangle the ray does not meet";
  EXPECT_EQ(f.nearer_missed, 0u) << "sketch missed a nearer hit that CGAL found";
  EXPECT_EQ(f.t_errors, 0u) << "t differs from CGAL's on the same triangle";
  EXPECT_LE(f.max_rel_dt, kTTolerance) << "t differs from CGAL's (well-conditioned hits)";
  // The requirements: no false miss on rays aimed at edges and vertices, and 99.99%
  // hit/miss agreement on the others. A robust false miss or false hit is a bug on any ray.
  EXPECT_EQ(f.false_misses, 0u) << "the ray really hits (robustly) but sketch misses";
  EXPECT_EQ(f.false_hits, 0u) << "the ray really misses (robustly) but sketch hits";
  if (f.kind != RayKind::edge && f.kind != RayKind::vertex) {
    EXPECT_GE(f.agreement_percent(), 99.99) << "hit/miss agreement with exact predicates";
  } else {
    EXPECT_EQ(f.crossing_disagreements, 0u)
        << "an aimed ray that crosses the surface at its target disagrees with the exact answer";
    const std::size_t touching = f.rays - f.crossing;
    EXPECT_LE(double(touching_disagreements(f)), kMaxTouchingDisagreement * double(touching))
        << "grazing " << f.grazing << " + t-junction " << f.tjunction << " of " << touching
        << " aimed rays that only touch the surface";
  }
  // A miss at a t-junction needs a vertex lying on another triangle's edge. In these meshes
  // (CGAL's collection and the synthetic ones) that happens only where degenerate triangles are
  // skipped and leave a gap of zero width (degtri_sliding); anywhere else it is a leak.
  if (!skipped_triangles) {
    EXPECT_EQ(f.tjunction, 0u) << "misses at t-junctions";
  }
}

/// Casts every kind of ray on one mesh with each builder, prints and checks each row; returns
/// the total.
Figures validate_mesh_rays(const NamedMesh& m, const std::vector<BvhBuilder>& builders,
                           const Budget& budget, std::uint64_t seed) {
  const ExactReference ref(m.mesh);
  describe(m, ref);
  const auto edges = rays::shared_edges(m.mesh);
  const std::vector<RaySet> sets = {rays::random_rays(m.mesh, budget.random, seed + 1),
                                    rays::stroke_rays(m.mesh, budget.stroke, seed + 2),
                                    rays::edge_rays(m.mesh, edges, budget.edge, seed + 3),
                                    rays::vertex_rays(m.mesh, budget.vertex, seed + 4)};
  Figures total;
  for (BvhBuilder b : builders) {
    MeshBvh::Options options;
    options.builder = b;
    const MeshBvh bvh(m.mesh, options);
    for (const RaySet& set : sets) {
      const Figures f = compare(m.name, builder_name(b), bvh, ref, set);
      print_figures(f);
      check(f, ref.usable_triangles() < m.mesh.triangle_count());
      total += f;
    }
  }
  return total;
}

class Timer {
 public:
  double seconds() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }

 private:
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

void print_total(const char* what, const Figures& total, const Timer& timer) {
  std::printf(
      "TOTAL %s: %zu rays, %zu sketch hits, agreement %.5f%%, %zu false misses, "
      "%zu false hits, %zu grazing, %zu t-junction, %zu t errors, max |dt|/t %.2e "
      "(%.2e over all hits), %.1f s\n",
      what, total.rays, total.sketch_hits, total.agreement_percent(), total.false_misses,
      total.false_hits, total.grazing, total.tjunction, total.t_errors, total.max_rel_dt,
      total.max_rel_dt_all, timer.seconds());
  std::fflush(stdout);
}

TEST(Validation, LargeScansSah) {
  const Timer timer;
  print_figures_header();
  Figures total;
  std::uint64_t seed = 100;
  for (const char* name : {"bunny00", "refined_elephant", "armadillo"})
    total += validate_mesh_rays(cgal_mesh(name), {BvhBuilder::sah}, {100000, 100000, 50000, 50000},
                                seed += 10);
  print_total("large scans, SAH", total, timer);
}

TEST(Validation, LargeScansMedian) {
  const Timer timer;
  print_figures_header();
  Figures total;
  std::uint64_t seed = 200;
  for (const char* name : {"bunny00", "armadillo"})
    total += validate_mesh_rays(cgal_mesh(name), {BvhBuilder::median}, {20000, 20000, 15000, 15000},
                                seed += 10);
  print_total("large scans, median", total, timer);
}

TEST(Validation, SmallDegenerateAndOpenMeshes) {
  const Timer timer;
  print_figures_header();
  Figures total;
  std::uint64_t seed = 300;
  for (const char* name :
       {"elephant-with-holes", "degtri_sliding", "cube-ouvert", "hole", "fold", "open_cube",
        "triangular_hole", "corner_with_hole", "hedra_open", "mesh_with_border", "quads_to_stitch",
        "cube", "tetrahedron", "icosahedron", "sphere", "pipe"})
    total += validate_mesh_rays(cgal_mesh(name), {BvhBuilder::sah, BvhBuilder::median},
                                {4000, 4000, 4000, 4000}, seed += 10);
  print_total("small, degenerate and open meshes", total, timer);
}

std::vector<NamedMesh> synthetic_meshes() {
  std::vector<NamedMesh> out;
  out.push_back({"jittered_sphere", jittered_sphere(150, 200, 0.3, {0, 0, 0}, 1.0, 7)});
  out.push_back({"far_jittered_sphere", jittered_sphere(100, 150, 0.3, {1000, -500, 250}, 2.0, 8)});
  out.push_back({"lattice_terrain", lattice_height_field(128, {0, 0, 0}, 9)});
  out.push_back({"far_lattice_terrain", lattice_height_field(96, {512, -256, 64}, 10)});
  return out;
}

TEST(Validation, SyntheticMeshes) {
  const Timer timer;
  print_figures_header();
  Figures total;
  std::uint64_t seed = 400;
  for (const NamedMesh& m : synthetic_meshes())
    total += validate_mesh_rays(m, {BvhBuilder::sah, BvhBuilder::median},
                                {15000, 15000, 15000, 15000}, seed += 10);
  print_total("synthetic meshes", total, timer);
}

TEST(Validation, BvhMatchesBruteForce) {
  const Timer timer;
  std::vector<NamedMesh> meshes;
  for (const char* name : {"bunny00", "refined_elephant", "armadillo", "elephant-with-holes",
                           "degtri_sliding", "cube-ouvert", "hole", "fold", "mesh_with_border"})
    meshes.push_back(cgal_mesh(name));
  for (NamedMesh& m : synthetic_meshes())
    meshes.push_back(std::move(m));
  std::printf("%-22s %-6s %-6s %8s %8s %6s %8s %8s %6s\n", "mesh", "bvh", "kind", "rays", "hits",
              "mism", "ms", "hinted", "mism");
  std::size_t all_rays = 0, all_hinted = 0;
  for (const NamedMesh& m : meshes) {
    // Brute force is O(triangles) per ray: about 4e8 triangle tests in all.
    const std::size_t per_kind = std::clamp<std::size_t>(
        6'000'000 / std::max<std::size_t>(m.mesh.triangle_count(), 1), 200, 5000);
    const auto edges = rays::shared_edges(m.mesh);
    // All sets get 5000 rays for the hinted check; brute force takes the first per_kind.
    const std::vector<RaySet> sets = {
        rays::random_rays(m.mesh, 5000, 501), rays::stroke_rays(m.mesh, 5000, 502),
        rays::edge_rays(m.mesh, edges, 5000, 503), rays::vertex_rays(m.mesh, 5000, 504)};
    for (BvhBuilder b : {BvhBuilder::sah, BvhBuilder::median}) {
      MeshBvh::Options options;
      options.builder = b;
      const MeshBvh bvh(m.mesh, options);
      for (const RaySet& set : sets) {
        const BruteForceFigures f = compare_brute_force(bvh, set, per_kind);
        std::printf("%-22s %-6s %-6s %8zu %8zu %6zu %8.1f %8zu %6zu\n", m.name.c_str(),
                    builder_name(b), rays::ray_kind_name(set.kind), f.rays, f.hits, f.mismatches,
                    f.ms, f.hinted_rays, f.hinted_mismatches);
        for (const auto& r : f.reproducers)
          std::printf("    reproducer: %s\n", r.c_str());
        EXPECT_EQ(f.mismatches, 0u)
            << m.name << " " << builder_name(b) << " " << rays::ray_kind_name(set.kind);
        EXPECT_EQ(f.hinted_mismatches, 0u)
            << m.name << " " << builder_name(b) << " " << rays::ray_kind_name(set.kind);
        all_rays += f.rays;
        all_hinted += f.hinted_rays;
      }
    }
  }
  std::printf("TOTAL brute force: %zu rays against brute force, %zu hinted, %.1f s\n", all_rays,
              all_hinted, timer.seconds());
}

TEST(Validation, CramerLeaksOnSharedEdgesWatertightDoesNot) {
  const Timer timer;
  std::vector<NamedMesh> meshes;
  for (const char* name : {"bunny00", "armadillo", "cube", "pipe", "hole", "mesh_with_border"})
    meshes.push_back(cgal_mesh(name));
  for (NamedMesh& m : synthetic_meshes())
    meshes.push_back(std::move(m));
  std::printf("%-22s %8s %8s %8s %8s %8s\n", "mesh", "rays", "through", "crossing", "cramer",
              "watertight");
  LeakFigures total;
  std::size_t all_rays = 0;
  for (const NamedMesh& m : meshes) {
    const ExactReference ref(m.mesh);
    const RaySet set = rays::edge_rays(m.mesh, rays::shared_edges(m.mesh), 30000, 600);
    const LeakFigures f = count_leaks(m.mesh, ref, set);
    std::printf("%-22s %8zu %8zu %8zu %8zu %8zu\n", m.name.c_str(), set.rays.size(),
                set.exact_through, f.crossing_rays, f.cramer_leaks, f.watertight_leaks);
    for (const auto& r : f.reproducers)
      std::printf("    reproducer: %s\n", r.c_str());
    total.crossing_rays += f.crossing_rays;
    total.cramer_leaks += f.cramer_leaks;
    total.watertight_leaks += f.watertight_leaks;
    all_rays += set.rays.size();
  }
  std::printf(
      "TOTAL leaks: %zu edge rays, %zu crossing, Cramer misses both neighbours on %zu, "
      "watertight on %zu, %.1f s\n",
      all_rays, total.crossing_rays, total.cramer_leaks, total.watertight_leaks, timer.seconds());
  EXPECT_GT(total.cramer_leaks, 0u) << "expected the reference Cramer test to leak somewhere";
  EXPECT_EQ(total.watertight_leaks, 0u);
}

/// Closest hit by Cramer's rule over every usable triangle: the reference test that leaks.
std::optional<MeshHit> cramer_closest_hit(const TriangleMesh& mesh, const Ray& ray) {
  std::optional<MeshHit> best;
  const RayD rd{Vec3d(ray.origin), Vec3d(ray.direction)};
  for (std::uint32_t k = 0; k < mesh.triangle_count(); ++k) {
    if (!triangle_usable(mesh, k)) continue;
    const auto& t = mesh.triangles[k];
    const auto h = intersect_cramer(rd, Vec3d(mesh.positions[t[0]]), Vec3d(mesh.positions[t[1]]),
                                    Vec3d(mesh.positions[t[2]]));
    if (h && (!best || h->t < best->t)) best = MeshHit{float(h->t), k, float(h->b1), float(h->b2)};
  }
  return best;
}

// The rules must catch a leaky engine: Cramer's rule, run through the same comparison, shows
// false misses (a single-layer terrain: a leak is a miss) and nearer hits missed (a closed cube:
// a leak hits the far side).
TEST(Validation, RulesCatchTheLeakyCramerEngine) {
  std::printf("The errors below are expected: this engine leaks by construction.\n");
  print_figures_header();
  std::vector<NamedMesh> meshes;
  meshes.push_back({"lattice_terrain_32", lattice_height_field(32, {0, 0, 0}, 11)});
  meshes.push_back(cgal_mesh("cube"));
  Figures total;
  std::size_t cube_touching = 0, cube_touching_disagreements = 0;
  for (const NamedMesh& m : meshes) {
    const ExactReference ref(m.mesh);
    const auto engine = [&m](const Ray& r) { return cramer_closest_hit(m.mesh, r); };
    for (const RaySet& set : {rays::edge_rays(m.mesh, rays::shared_edges(m.mesh), 5000, 700),
                              rays::vertex_rays(m.mesh, 5000, 701)}) {
      const Figures f = compare(m.name, "cramer", m.mesh, engine, ref, set);
      print_figures(f);
      total += f;
      if (m.name == "cube") {
        cube_touching += f.rays - f.crossing;
        cube_touching_disagreements += touching_disagreements(f);
      }
    }
  }
  EXPECT_GT(total.false_misses, 0u);
  EXPECT_GT(total.nearer_missed, 0u);
  // And the bound on the grazing bucket: Cramer's rule leaves edges and vertices out, so it
  // disagrees on nearly every aimed ray that only touches the cube.
  EXPECT_GT(double(cube_touching_disagreements), kMaxTouchingDisagreement * double(cube_touching));
}

}  // namespace
}  // namespace sketch::validation
