// SPDX-License-Identifier: GPL-3.0-or-later
// sketch3d-cli info --mesh M [--json]: triangle count, bounds, and both builders' BVH stats.
#include <cstdio>

#include "cli/arguments.h"
#include "cli/commands.h"
#include "cli/mesh_setup.h"

namespace sketch::cli {

int run_info(const std::vector<std::string>& argv) {
  const Arguments args(argv, {"mesh"}, {});
  const std::string path = args.required("mesh");
  const app::LoadedMesh loaded = load_mesh_reporting(path);
  const TriangleMesh& mesh = loaded.mesh;
  const WorldBounds b = mesh.world_bounds();
  const Vec3d& o = mesh.origin;
  std::printf("mesh: %s\n", path.c_str());
  std::printf("vertices: %zu\ntriangles: %zu\n", mesh.positions.size(), mesh.triangle_count());
  std::printf("degenerate triangles: %zu\nnon-finite vertices: %zu\n",
              loaded.report.degenerate_triangles, loaded.report.non_finite_vertices);
  std::printf("bounds: [%.12g %.12g %.12g] - [%.12g %.12g %.12g]\n", b.lower.x, b.lower.y,
              b.lower.z, b.upper.x, b.upper.y, b.upper.z);
  // Vertices are stored as floats relative to this point (double); see the README.
  std::printf("origin: %.17g %.17g %.17g\n", o.x, o.y, o.z);
  for (BvhBuilder builder : {BvhBuilder::sah, BvhBuilder::median}) {
    const TimedBvh timed = build_timed(mesh, builder);
    const BvhStats s = timed.bvh->stats();
    std::printf(
        "bvh %-6s: build %.1f ms, %zu nodes, %zu leaves, depth %zu, max leaf %zu, SAH cost %.2f, "
        "%zu bytes\n",
        builder == BvhBuilder::sah ? "sah" : "median", timed.build_ms, s.nodes, s.leaves, s.depth,
        s.max_leaf_size, s.sah_cost, s.bytes);
  }
  return 0;
}

}  // namespace sketch::cli
