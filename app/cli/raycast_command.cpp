// SPDX-License-Identifier: GPL-3.0-or-later
// sketch3d-cli raycast --mesh M --rays R [--out H] [--builder sah|median] [--any-hit]
#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>

#include "cli/arguments.h"
#include "cli/commands.h"
#include "cli/mesh_setup.h"
#include "cli/ray_file.h"

namespace sketch::cli {

int run_raycast(const std::vector<std::string>& argv) {
  const Arguments args(argv, {"mesh", "rays", "out", "builder"}, {"any-hit"});
  const std::string mesh_path = args.required("mesh");
  const std::string rays_path = args.required("rays");
  const BvhBuilder builder = parse_builder(args.value("builder").value_or("sah"));
  const bool any_hit = args.flag("any-hit");

  const std::vector<RayD> rays = read_rays_file(rays_path);
  const app::LoadedMesh loaded = load_mesh_reporting(mesh_path);
  const TimedBvh timed = build_timed(loaded.mesh, builder);

  // Cast everything first, then write, so the timing is of the queries alone.
  std::vector<std::optional<MeshHit>> hits(rays.size());
  std::vector<char> occluded(any_hit ? rays.size() : 0);
  // The rays are in world coordinates; the BVH is in the mesh's own frame. The origin is
  // subtracted in double before rounding, so a georeferenced scan loses nothing. A
  // translation leaves t, triangle and barycentrics as they are.
  std::vector<Ray> local(rays.size());
  for (std::size_t i = 0; i < rays.size(); ++i)
    local[i] = RayD{rays[i].origin - loaded.mesh.origin, rays[i].direction}.to_float();
  const auto start = std::chrono::steady_clock::now();
  for (std::size_t i = 0; i < rays.size(); ++i) {
    if (any_hit)
      occluded[i] = timed.bvh->any_hit(local[i]);
    else
      hits[i] = timed.bvh->closest_hit(local[i]);
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  std::ofstream file;
  std::ostream* out = &std::cout;
  if (auto path = args.value("out")) {
    file.open(*path);
    if (!file) throw UsageError(*path + ": cannot write file");
    out = &file;
  }
  std::size_t hit_count = 0;
  char line[128];
  for (std::size_t i = 0; i < rays.size(); ++i) {
    if (any_hit) {
      // Any-hit answers only "is something there": no t, triangle or barycentrics.
      hit_count += occluded[i] ? 1 : 0;
      *out << (occluded[i] ? "1\n" : "0\n");
      continue;
    }
    if (const auto& h = hits[i]) {
      ++hit_count;
      std::snprintf(line, sizeof line, "1 %.9g %u %.9g %.9g\n", h->t, h->triangle, h->b1, h->b2);
    } else {
      std::snprintf(line, sizeof line, "0 -1 -1 0 0\n");
    }
    *out << line;
  }
  out->flush();
  if (!*out) throw UsageError("writing the hits failed");

  std::fprintf(stderr,
               "raycast: %zu triangles, %s BVH built in %.1f ms, %zu rays, %zu hits, %.2f "
               "Mrays/s%s\n",
               loaded.mesh.triangle_count(), builder == BvhBuilder::sah ? "SAH" : "median",
               timed.build_ms, rays.size(), hit_count,
               seconds > 0 ? rays.size() / seconds * 1e-6 : 0.0, any_hit ? " (any-hit)" : "");
  return 0;
}

}  // namespace sketch::cli
