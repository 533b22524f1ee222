// SPDX-License-Identifier: GPL-3.0-or-later
// sketch3d-cli export DOC [--format vtp|obj|csv|mrk.json|pp|wadm.jsonld] --out F
//                    [--coordinates LPS|RAS]
#include <cstdio>

#include "cli/arguments.h"
#include "cli/commands.h"
#include "sketch/document/exports.h"

namespace sketch::cli {

int run_export(const std::vector<std::string>& argv) {
  const Arguments args(argv, {"format", "out", "coordinates"}, {});
  if (args.positional().size() != 1)
    throw UsageError("export needs one document: export DOC --format F --out FILE");
  const std::string in_path = args.positional()[0];
  const std::string out_path = args.required("out");
  ExportFormat format;
  ExportOptions options;
  try {
    const auto name = args.value("format");
    format = name ? parse_export_format(*name) : export_format_of(out_path);
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  if (auto c = args.value("coordinates")) {
    if (*c != "LPS" && *c != "RAS") throw UsageError("--coordinates must be LPS or RAS");
    options.markups_coordinate_system = *c;
  }
  const Document doc = load_document(in_path);
  for (const std::string& w : check_mesh_files(doc))
    std::fprintf(stderr, "sketch3d-cli export: %s: warning: %s\n", in_path.c_str(), w.c_str());
  export_document(doc, out_path, format, options);
  std::fprintf(stderr, "export: %zu strokes, %zu curves, %zu markups to %s\n", doc.strokes.size(),
               doc.curves.size(), doc.markups.size(), out_path.c_str());
  return 0;
}

}  // namespace sketch::cli
