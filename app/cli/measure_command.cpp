// SPDX-License-Identifier: GPL-3.0-or-later
// sketch3d-cli measure DOC [--mesh M]... [--csv OUT]: the measurements table of a document.
#include <cstdio>
#include <iostream>
#include <optional>
#include <sstream>

#include "cli/arguments.h"
#include "cli/commands.h"
#include "cli/mesh_setup.h"
#include "geodesic/surface_distances.h"
#include "sketch/annotations/measurements.h"
#include "sketch/document/exports.h"

namespace sketch::cli {

int run_measure(const std::vector<std::string>& argv) {
  const Arguments args(argv, {"mesh", "csv"}, {"no-meshes"});
  if (args.positional().size() != 1)
    throw UsageError("measure needs one document: measure DOC [--mesh M]... [--csv OUT]");
  const std::string in_path = args.positional()[0];
  Document doc = load_document(in_path);
  for (const std::string& w : check_mesh_files(doc))
    std::fprintf(stderr, "sketch3d-cli measure: %s: warning: %s\n", in_path.c_str(), w.c_str());
  // Areas need the meshes; --no-meshes measures what the document alone holds.
  std::optional<Scene> scene;
  if (!args.flag("no-meshes")) scene = load_document_scene(doc, args.values("mesh"));
  // Lines and open curves on a mesh get the exact geodesic between their ends.
  std::optional<geodesic::SurfaceDistances> along;
  if (scene) along.emplace(*scene);
  const std::vector<Measurement> rows = measure_document(doc, scene ? &*scene : nullptr, nullptr,
                                                         along ? along->function() : nullptr);
  std::ostringstream csv;
  write_measurements_csv(rows, csv);
  if (auto out = args.value("csv")) {
    save_text_atomically(*out, csv.str());
  } else {
    std::cout << csv.str();
  }
  for (const Measurement& r : rows)
    if (!r.note.empty())
      std::fprintf(stderr, "sketch3d-cli measure: annotation %d: %s\n", r.id, r.note.c_str());
  std::fprintf(stderr, "measure: %zu annotations (unit: %s)\n", rows.size(),
               doc.unit.empty() ? "none" : doc.unit.c_str());
  return 0;
}

}  // namespace sketch::cli
