// SPDX-License-Identifier: GPL-3.0-or-later
#include "cli/mesh_setup.h"

#include <chrono>
#include <iostream>

#include "cli/arguments.h"

namespace sketch::cli {

app::LoadedMesh load_mesh_reporting(const std::string& path) {
  app::LoadedMesh loaded = app::load_mesh(path);
  const std::string warning = loaded.report.warning();
  if (!warning.empty()) std::cerr << "sketch3d-cli: " << path << ": warning: " << warning << "\n";
  return loaded;
}

BvhBuilder parse_builder(const std::string& name) {
  if (name == "sah") return BvhBuilder::sah;
  if (name == "median") return BvhBuilder::median;
  throw UsageError("--builder must be 'sah' or 'median', not '" + name + "'");
}

TimedBvh build_timed(const TriangleMesh& mesh, BvhBuilder builder) {
  MeshBvh::Options options;
  options.builder = builder;
  const auto start = std::chrono::steady_clock::now();
  auto bvh = std::make_unique<MeshBvh>(mesh, options);
  const auto stop = std::chrono::steady_clock::now();
  return {std::move(bvh), std::chrono::duration<double, std::milli>(stop - start).count()};
}

}  // namespace sketch::cli
