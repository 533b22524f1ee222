// SPDX-License-Identifier: GPL-3.0-or-later
// Shared steps of the CLI commands: load a mesh (warning on stderr) and build its BVH, timed.
#pragma once

#include <memory>
#include <string>

#include <vector>

#include "common/mesh_loader.h"
#include "sketch/bvh/mesh_bvh.h"
#include "sketch/document/document.h"

namespace sketch::cli {

/// Loads `path`, printing validation warnings to stderr as "sketch3d-cli: FILE: warning".
app::LoadedMesh load_mesh_reporting(const std::string& path);

/// "sah" or "median"; anything else throws UsageError.
BvhBuilder parse_builder(const std::string& name);

struct TimedBvh {
  std::unique_ptr<MeshBvh> bvh;
  double build_ms;
};
TimedBvh build_timed(const TriangleMesh& mesh, BvhBuilder builder);

/// The scene of a document: its meshes loaded from their paths, or from `mesh_paths` when given
/// (one per document mesh, in order; they replace the recorded paths in `doc`), then its
/// planes. Throws UsageError when the count of `mesh_paths` does not match.
Scene load_document_scene(Document& doc, const std::vector<std::string>& mesh_paths);

}  // namespace sketch::cli
