// SPDX-License-Identifier: GPL-3.0-or-later
// sketch3d-cli import DOC [--mesh M]... --from F.mrk.json|F.pp [--max-distance D]
//     [--coordinates LPS|RAS] [--no-walk] --out DOC2
// Reads 3D Slicer markups or MeshLab PickPoints onto the document's meshes (docs/interop.md)
// and prints how far each point was from the surface.
#include <cstdio>
#include <string>

#include "cli/arguments.h"
#include "cli/commands.h"
#include "cli/mesh_setup.h"
#include "sketch/document/interop.h"
#include "sketch/mesh/content_hash.h"

namespace sketch::cli {

int run_import(const std::vector<std::string>& argv) {
  const Arguments args(argv, {"mesh", "from", "max-distance", "coordinates", "out"}, {"no-walk"});
  if (args.positional().size() != 1)
    throw UsageError(
        "import needs one document: import DOC [--mesh M]... --from F.mrk.json|F.pp --out DOC2");
  const std::string in_path = args.positional()[0];
  const std::string from = args.required("from");
  const std::string out_path = args.required("out");
  ImportOptions options;
  if (auto d = args.value("max-distance"))
    options.max_distance = parse_positive("max-distance", *d);
  if (auto c = args.value("coordinates")) {
    if (*c != "LPS" && *c != "RAS") throw UsageError("--coordinates must be LPS or RAS");
    options.world_coordinate_system = *c;
  }
  options.walk_curves = !args.flag("no-walk");

  Document doc = load_document(in_path);
  const std::vector<std::string> mesh_paths = args.values("mesh");
  const Scene scene = load_document_scene(doc, mesh_paths);
  // Bindings in the file are trusted only for the mesh really loaded: with --mesh, its hash.
  for (std::size_t i = 0; i < mesh_paths.size(); ++i) {
    const std::string hash = file_content_hash(mesh_paths[i]);
    if (!doc.meshes[i].hash.empty() && doc.meshes[i].hash != hash)
      std::fprintf(stderr, "sketch3d-cli import: %s: warning: not the mesh the document recorded\n",
                   mesh_paths[i].c_str());
    doc.meshes[i].hash = hash;
  }
  if (mesh_paths.empty())
    for (const std::string& w : check_mesh_files(doc))
      std::fprintf(stderr, "sketch3d-cli import: %s: warning: %s\n", in_path.c_str(), w.c_str());

  const ImportReport report = import_annotations(doc, scene, from, options);
  save_document(doc, out_path);
  std::fprintf(stderr, "import: %s: %s", from.c_str(), report.summary().c_str());
  std::fprintf(stderr, "import: wrote %s\n", out_path.c_str());
  return 0;
}

}  // namespace sketch::cli
