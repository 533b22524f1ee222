// SPDX-License-Identifier: GPL-3.0-or-later
#include "cli/mesh_setup.h"

#include <chrono>
#include <iostream>
#include <memory>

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

Scene load_document_scene(Document& doc, const std::vector<std::string>& mesh_paths) {
  if (!mesh_paths.empty() && mesh_paths.size() != doc.meshes.size())
    throw UsageError("the document has " + std::to_string(doc.meshes.size()) +
                     " meshes: give one --mesh for each, in order, or none to use their paths");
  std::vector<std::shared_ptr<const TriangleMesh>> meshes;
  for (std::size_t i = 0; i < doc.meshes.size(); ++i) {
    if (!mesh_paths.empty()) doc.meshes[i].path = mesh_paths[i];
    meshes.push_back(std::make_shared<const TriangleMesh>(
        load_mesh_reporting(doc.meshes[i].path.string()).mesh));
  }
  return make_scene(doc, meshes);
}

}  // namespace sketch::cli
