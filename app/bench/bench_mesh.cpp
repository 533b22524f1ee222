// SPDX-License-Identifier: GPL-3.0-or-later
// sketch3d-cli bench-mesh --mesh M --out O.ply [--subdivide 4,3]: bigger meshes for the bench,
// made from a real scan so the triangle distribution stays scan-like. Step "4" splits every
// triangle at its edge midpoints (shared midpoints are merged, the surface stays watertight);
// step "3" splits it at its centroid. The dragon (871k) with 4,3 gives 10.5M triangles.
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>
#include <unordered_map>

#include "cli/arguments.h"
#include "cli/commands.h"
#include "cli/mesh_setup.h"

namespace sketch::cli {
namespace {

TriangleMesh split4(const TriangleMesh& in) {
  TriangleMesh out;
  out.positions = in.positions;
  std::unordered_map<std::uint64_t, std::uint32_t> midpoints;
  midpoints.reserve(in.triangle_count() * 2);
  auto mid = [&](std::uint32_t a, std::uint32_t b) {
    const std::uint64_t key = (std::uint64_t(std::min(a, b)) << 32) | std::max(a, b);
    auto [it, inserted] = midpoints.emplace(key, std::uint32_t(out.positions.size()));
    if (inserted) out.positions.push_back((in.positions[a] + in.positions[b]) * 0.5f);
    return it->second;
  };
  out.triangles.reserve(in.triangle_count() * 4);
  for (const auto& t : in.triangles) {
    const std::uint32_t ab = mid(t[0], t[1]), bc = mid(t[1], t[2]), ca = mid(t[2], t[0]);
    out.triangles.push_back({t[0], ab, ca});
    out.triangles.push_back({ab, t[1], bc});
    out.triangles.push_back({ca, bc, t[2]});
    out.triangles.push_back({ab, bc, ca});
  }
  return out;
}

TriangleMesh split3(const TriangleMesh& in) {
  TriangleMesh out;
  out.positions = in.positions;
  out.triangles.reserve(in.triangle_count() * 3);
  for (const auto& t : in.triangles) {
    const auto c = std::uint32_t(out.positions.size());
    out.positions.push_back((in.positions[t[0]] + in.positions[t[1]] + in.positions[t[2]]) *
                            (1.0f / 3.0f));
    out.triangles.push_back({t[0], t[1], c});
    out.triangles.push_back({t[1], t[2], c});
    out.triangles.push_back({t[2], t[0], c});
  }
  return out;
}

void write_binary_ply(const TriangleMesh& mesh, const std::string& path) {
  std::ofstream f(path, std::ios::binary);
  if (!f) throw UsageError(path + ": cannot write file");
  f << "ply\nformat binary_little_endian 1.0\ncomment sketch3d-cli bench-mesh\nelement vertex "
    << mesh.positions.size() << "\nproperty float x\nproperty float y\nproperty float z\n"
    << "element face " << mesh.triangle_count()
    << "\nproperty list uchar int vertex_indices\nend_header\n";
  f.write(reinterpret_cast<const char*>(mesh.positions.data()),
          std::streamsize(mesh.positions.size() * sizeof(Vec3f)));
  for (const auto& t : mesh.triangles) {
    const unsigned char n = 3;
    f.write(reinterpret_cast<const char*>(&n), 1);
    f.write(reinterpret_cast<const char*>(t.data()), 12);
  }
  if (!f) throw UsageError(path + ": writing failed");
}

}  // namespace

int run_bench_mesh(const std::vector<std::string>& argv) {
  const Arguments args(argv, {"mesh", "out", "subdivide"}, {});
  TriangleMesh mesh = load_mesh_reporting(args.required("mesh")).mesh;
  const std::string out = args.required("out");
  std::stringstream steps(args.value("subdivide").value_or("4,3"));
  std::string step;
  while (std::getline(steps, step, ',')) {
    if (step == "4")
      mesh = split4(mesh);
    else if (step == "3")
      mesh = split3(mesh);
    else
      throw UsageError("--subdivide takes steps 4 and 3, separated by commas, not '" + step + "'");
  }
  write_binary_ply(mesh, out);
  std::fprintf(stderr, "bench-mesh: %zu triangles, %zu vertices -> %s\n", mesh.triangle_count(),
               mesh.positions.size(), out.c_str());
  return 0;
}

}  // namespace sketch::cli
